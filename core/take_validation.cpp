#include "take_validation.h"

#include "input_error.h"

#include <cmath>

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
        throw InputError(file, {}, "the take has " + std::to_string(take.frames.cols())
                                       + " columns but " + std::to_string(take.channelNames.size())
                                       + " channel names");
    for (Eigen::Index r = 0; r < take.frames.rows(); ++r) {
        for (Eigen::Index c = 0; c < take.frames.cols(); ++c) {
            if (!std::isfinite(take.frames(r, c)))
                throw InputError(file, "frame " + std::to_string(r + 1) + ", column " + std::to_string(c + 1),
                                 "value is not finite (NaN or Inf)");
        }
    }
    if (take.frames.cwiseAbs().maxCoeff() == 0.0)
        throw InputError(file, {}, "every value is zero: the take carries no motion");
}

} // namespace motiondex
