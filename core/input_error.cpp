// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "input_error.h"

namespace motiondex {

static std::string composeMessage(const std::string &file, const std::string &where,
                                  const std::string &reason)
{
    std::string message = file.empty() ? std::string("<input>") : file;
    if (!where.empty())
        message += ": " + where;
    return message + ": " + reason;
}

InputError::InputError(std::string file, std::string where, std::string reason)
    : std::runtime_error(composeMessage(file, where, reason))
    , m_file(std::move(file))
    , m_where(std::move(where))
    , m_reason(std::move(reason))
{}

} // namespace motiondex
