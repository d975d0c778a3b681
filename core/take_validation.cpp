// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "take_validation.h"

#include "input_error.h"
#include "input_limits.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace motiondex {

void validateTake(const Take &take)
{
    const std::string &file = take.source;
    if (take.frames.cols() == 0)
        throw InputError(file, {}, "the take has no attributes (columns)");
    if (take.frames.rows() == 0)
        throw InputError(file, {}, "the take is empty: no frames");
    if (take.frames.rows() < 2)
        throw InputError(file, {}, "the take has a single frame; a motion needs at least two");
    if (!take.channelNames.empty() && Eigen::Index(take.channelNames.size()) != take.frames.cols())
        throw InputError(file, {},
                         "the take has " + std::to_string(take.frames.cols()) + " columns but "
                             + std::to_string(take.channelNames.size()) + " channel names");
    const auto number = [](double value) {
        std::ostringstream text;
        text << value;
        return text.str();
    };
    const auto where = [](Eigen::Index r, Eigen::Index c) {
        return "frame " + std::to_string(r + 1) + ", column " + std::to_string(c + 1);
    };
    double peak = 0.0;
    for (Eigen::Index r = 0; r < take.frames.rows(); ++r) {
        for (Eigen::Index c = 0; c < take.frames.cols(); ++c) {
            const double value = take.frames(r, c);
            if (!std::isfinite(value))
                throw InputError(file, where(r, c), "value is not finite (NaN or Inf)");
            if (std::abs(value) > limits::kMaxAbsValue)
                throw InputError(file, where(r, c),
                                 "value " + number(value) + " is beyond the limit of ±" + number(limits::kMaxAbsValue)
                                     + " (its square overflows the decomposition)");
            peak = std::max(peak, std::abs(value));
        }
    }
    if (peak == 0.0)
        throw InputError(file, {}, "every value is zero: the take carries no motion");
    if (peak < limits::kMinPeakAbsValue)
        throw InputError(file, {},
                         "the largest value is " + number(peak) + ", below the limit of "
                             + number(limits::kMinPeakAbsValue) + " (its square underflows the decomposition)");
}

} // namespace motiondex
