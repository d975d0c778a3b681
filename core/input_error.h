// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <stdexcept>
#include <string>

namespace motiondex {

// Bad input: names the file, the place in it ("line 12", "byte 512",
// "parameter POINT:RATE") and what is wrong. Every reader and validator throws
// this and nothing else for malformed data, so callers can report and go on.
class InputError : public std::runtime_error
{
public:
    InputError(std::string file, std::string where, std::string reason);

    const std::string &file() const { return m_file; }
    const std::string &where() const { return m_where; }
    const std::string &reason() const { return m_reason; }

private:
    std::string m_file;
    std::string m_where;
    std::string m_reason;
};

} // namespace motiondex
