// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

namespace motiondex {

// Stops the optimiser from dropping a timed loop whose result is otherwise unused.
template<typename T>
inline void keepAlive(const T &value)
{
    asm volatile("" : : "g"(&value) : "memory");
}

} // namespace motiondex
