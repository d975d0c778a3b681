// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

namespace motiondex {

class ReaderRegistry;

// Adds every reader core/ has, in lookup order.
void registerBuiltinReaders(ReaderRegistry &registry);

} // namespace motiondex
