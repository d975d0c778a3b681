// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "builtin_readers.h"

#include "asf_amc_reader.h"
#include "bvh_reader.h"
#include "c3d_reader.h"
#include "delimited_text_reader.h"
#include "mvnx_reader.h"
#include "reader_registry.h"
#include "trc_reader.h"

namespace motiondex {

void registerBuiltinReaders(ReaderRegistry &registry)
{
    // By content the first reader that recognises a file wins: the formats
    // with a signature of their own come before delimited text, which
    // recognises most text.
    registry.add(std::make_unique<TrcReader>());
    registry.add(std::make_unique<MvnxReader>());
    registry.add(std::make_unique<DelimitedTextReader>());
    registry.add(std::make_unique<C3dReader>());
    registry.add(std::make_unique<BvhReader>());
    registry.add(std::make_unique<AsfAmcReader>());
}

} // namespace motiondex
