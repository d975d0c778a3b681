// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "take_reader.h"

#include <memory>

namespace motiondex {

class ReaderRegistry
{
public:
    // All readers the core has.
    static const ReaderRegistry &instance();

    void add(std::unique_ptr<TakeReader> reader);

    // By extension, then by content; nullptr when no reader fits.
    const TakeReader *readerFor(const std::filesystem::path &file) const;
    bool hasReaderForExtension(const std::filesystem::path &file) const;
    const std::vector<std::unique_ptr<TakeReader>> &readers() const { return m_readers; }

    // Throws InputError when no reader fits or the file is bad.
    Take read(const std::filesystem::path &file, const ReadOptions &options = {}) const;

private:
    std::vector<std::unique_ptr<TakeReader>> m_readers;
};

// Reads up to `bytes` bytes of the start of a file (for content sniffing).
// Throws InputError unless `file` is a regular file (or a link to one) within
// limits::kMaxFileBytes: says what it is instead (missing, a dangling link, a
// folder, a FIFO or device), without opening it.
void checkReadableFile(const std::filesystem::path &file);

std::string readFileHead(const std::filesystem::path &file, std::size_t bytes = 512);

} // namespace motiondex
