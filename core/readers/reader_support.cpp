// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "reader_support.h"

#include "input_error.h"
#include "input_limits.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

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

FileBytes readTextFile(const std::filesystem::path &file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw InputError(file.string(), {}, "cannot open the file for reading");
    std::vector<char> chunk(std::size_t(1) << 20);
    std::uint64_t offset = 0; // of the chunk's first byte
    std::uint64_t line = 1;
    std::uint64_t lineStart = 0; // offset of the current line's first byte
    while (in) {
        in.read(chunk.data(), std::streamsize(chunk.size()));
        const std::size_t got = std::size_t(in.gcount());
        if (got == 0)
            break;
        const char *begin = chunk.data();
        const char *end = begin + got;
        if (const void *nul = std::memchr(begin, '\0', got))
            throw InputError(
                file.string(), "byte " + std::to_string(offset + std::uint64_t(static_cast<const char *>(nul) - begin)),
                "a NUL byte: binary data, not a text take (a text saved as UTF-16 must be saved as UTF-8)");
        for (const char *at = begin; (at = static_cast<const char *>(std::memchr(at, '\n', std::size_t(end - at))));
             ++at) {
            const std::uint64_t newline = offset + std::uint64_t(at - begin);
            if (newline - lineStart > limits::kMaxLineBytes)
                break;
            lineStart = newline + 1;
            ++line;
        }
        if (offset + got - lineStart > limits::kMaxLineBytes)
            throw InputError(file.string(), "line " + std::to_string(line),
                             "longer than the limit of " + std::to_string(limits::kMaxLineBytes >> 20)
                                 + " MiB per line of a text take");
        offset += got;
    }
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
