// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "take.h"

namespace motiondex {

// Rejects what no index can use: fewer than two frames, no attributes, a
// non-finite value, or a matrix of zeros (its SVD has no direction). A constant
// channel is valid: idle sensors are real data. Throws InputError naming the file.
void validateTake(const Take &take);

} // namespace motiondex
