// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "reader_registry.h"

#include "builtin_readers.h"
#include "input_error.h"
#include "input_limits.h"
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
    checkReadableFile(file);
    const TakeReader *reader = readerFor(file);
    if (!reader)
        throw InputError(file.string(), {}, "no reader recognises this file's extension or content");
    return reader->read(file, options);
}

void checkReadableFile(const std::filesystem::path &file)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(file, ec);
    if (!fs::exists(status)) {
        if (fs::is_symlink(fs::symlink_status(file, ec)))
            throw InputError(file.string(), {},
                             "a symbolic link to a missing file (" + fs::read_symlink(file, ec).string() + ")");
        throw InputError(file.string(), {}, "no such file");
    }
    if (fs::is_directory(status))
        throw InputError(file.string(), {}, "a folder, not a take file (import the folder to read the takes in it)");
    if (!fs::is_regular_file(status))
        throw InputError(file.string(), {},
                         std::string("not a regular file but a ")
                             + (fs::is_fifo(status)             ? "FIFO"
                                : fs::is_socket(status)         ? "socket"
                                : fs::is_block_file(status)     ? "block device"
                                : fs::is_character_file(status) ? "character device"
                                                                : "special file")
                             + "; only files are read");
    const std::uintmax_t size = fs::file_size(file, ec);
    if (!ec && size > limits::kMaxFileBytes)
        throw InputError(file.string(), {},
                         "the file is " + std::to_string(size) + " bytes, more than the limit of "
                             + std::to_string(limits::kMaxFileBytes) + " for one take; cut the recording into takes");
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
