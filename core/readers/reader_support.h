// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

// Small helpers every reader uses, kept in one place so that they fail alike.
namespace motiondex {

// A file's bytes in memory, read in one go into a buffer that is not zero-filled
// first (for a 100 MB file the zero-fill cost as much as the read).
class FileBytes
{
public:
    explicit FileBytes(const std::filesystem::path &file);
    std::string_view view() const { return {m_data.get(), m_size}; }
    operator std::string_view() const { return view(); }
    std::size_t size() const { return m_size; }

private:
    std::unique_ptr<char[]> m_data;
    std::size_t m_size = 0;
};

// The whole file in one read; throws InputError naming the file. The registry
// has checked its size against limits::kMaxFileBytes before a reader gets it.
FileBytes readWholeFile(const std::filesystem::path &file);
// The same for a text format, after a streaming pass that refuses, naming the
// byte or line, a NUL byte (binary data, or UTF-16 text) or a line longer than
// limits::kMaxLineBytes: what a text take cannot hold is found in the first
// MiB read, not after the whole file is in memory.
FileBytes readTextFile(const std::filesystem::path &file);

// A decimal or scientific number taking the whole field ("+1.5" allowed), or nullopt.
std::optional<double> toNumber(std::string_view field);

std::string lowerCase(std::string_view text);

// Walks a text line by line ('\n'; a '\r' stays in the line) and counts lines
// from 1, for errors that say "line N".
class LineCursor
{
public:
    explicit LineCursor(std::string_view text)
        : m_text(text)
    {}

    bool next(std::string_view &line)
    {
        if (m_pos > m_text.size())
            return false;
        std::size_t end = m_text.find('\n', m_pos);
        if (end == std::string_view::npos)
            end = m_text.size();
        line = m_text.substr(m_pos, end - m_pos);
        m_pos = end + 1;
        ++m_number;
        return true;
    }
    std::size_t number() const { return m_number; }
    std::size_t remainingBytes() const { return m_pos >= m_text.size() ? 0 : m_text.size() - m_pos; }

private:
    std::string_view m_text;
    std::size_t m_pos = 0;
    std::size_t m_number = 0;
};

} // namespace motiondex
