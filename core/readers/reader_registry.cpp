#include "reader_registry.h"

#include "builtin_readers.h"
#include "input_error.h"
#include "reader_support.h"

#include <algorithm>
#include <fstream>

namespace motiondex {

static std::string lowerExtension(const std::filesystem::path &file)
{
    return lowerCase(file.extension().string());
}

const ReaderRegistry &ReaderRegistry::instance()
{
    static const ReaderRegistry registry = [] {
        ReaderRegistry r;
        registerBuiltinReaders(r);
        return r;
    }();
    return registry;
}

void ReaderRegistry::add(std::unique_ptr<TakeReader> reader)
{
    m_readers.push_back(std::move(reader));
}

bool ReaderRegistry::hasReaderForExtension(const std::filesystem::path &file) const
{
    const std::string ext = lowerExtension(file);
    return std::any_of(m_readers.begin(), m_readers.end(), [&](const auto &reader) {
        const auto exts = reader->extensions();
        return std::find(exts.begin(), exts.end(), ext) != exts.end();
    });
}

const TakeReader *ReaderRegistry::readerFor(const std::filesystem::path &file) const
{
    const std::string ext = lowerExtension(file);
    for (const auto &reader : m_readers) {
        const auto exts = reader->extensions();
        if (std::find(exts.begin(), exts.end(), ext) != exts.end())
            return reader.get();
    }
    const std::string head = readFileHead(file);
    for (const auto &reader : m_readers)
        if (reader->recognises(head))
            return reader.get();
    return nullptr;
}

Take ReaderRegistry::read(const std::filesystem::path &file, const ReadOptions &options) const
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw InputError(file.string(), {}, "no such file");
    const TakeReader *reader = readerFor(file);
    if (!reader)
        throw InputError(file.string(), {}, "no reader recognises this file's extension or content");
    return reader->read(file, options);
}

std::string readFileHead(const std::filesystem::path &file, std::size_t bytes)
{
    std::ifstream in(file, std::ios::binary);
    std::string head(bytes, '\0');
    in.read(head.data(), std::streamsize(bytes));
    head.resize(std::size_t(std::max<std::streamsize>(0, in.gcount())));
    return head;
}

} // namespace motiondex
