#include "reader_support.h"

#include "input_error.h"

#include <algorithm>
#include <charconv>
#include <fstream>

namespace motiondex {

FileBytes::FileBytes(const std::filesystem::path &file)
{
    std::ifstream in(file, std::ios::binary | std::ios::ate);
    if (!in)
        throw InputError(file.string(), {}, "cannot open the file for reading");
    const std::streamoff size = in.tellg();
    if (size < 0)
        throw InputError(file.string(), {}, "cannot tell the file's size");
    m_size = std::size_t(size);
    m_data.reset(new char[std::max<std::size_t>(m_size, 1)]); // default-initialised: no zero-fill
    in.seekg(0);
    if (!in.read(m_data.get(), size))
        throw InputError(file.string(), {}, "reading the file failed (it may have been shortened while it was read)");
}

FileBytes readWholeFile(const std::filesystem::path &file)
{
    return FileBytes(file);
}

std::optional<double> toNumber(std::string_view field)
{
    if (!field.empty() && field.front() == '+')
        field.remove_prefix(1);
    if (field.empty())
        return std::nullopt;
    double value = 0;
    const char *end = field.data() + field.size();
    const auto result = std::from_chars(field.data(), end, value);
    if (result.ec != std::errc() || result.ptr != end)
        return std::nullopt;
    return value;
}

std::string lowerCase(std::string_view text)
{
    std::string lower(text);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return lower;
}

} // namespace motiondex
