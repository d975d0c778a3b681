// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "input_normalisation.h"

#include <cctype>
#include <cmath>
#include <stdexcept>

namespace motiondex {

namespace {

// 1/spread, or 1 for a channel that never varies (its values become 0, never a division by 0).
Eigen::VectorXd inverseSpread(const Eigen::VectorXd &variance, const Eigen::VectorXd &mean)
{
    Eigen::VectorXd scale = Eigen::VectorXd::Ones(variance.size());
    for (Eigen::Index c = 0; c < variance.size(); ++c) {
        const double spread = std::sqrt(std::max(0.0, variance(c)));
        if (spread > 1e-12 * std::max(1.0, std::abs(mean(c))))
            scale(c) = 1.0 / spread;
    }
    return scale;
}

} // namespace

const char *normalisationName(Normalisation kind)
{
    switch (kind) {
    case Normalisation::None: return "none";
    case Normalisation::Channels: return "channels";
    case Normalisation::Centred: return "centred";
    case Normalisation::CentredScaled: return "centred-scaled";
    }
    return "none";
}

std::optional<Normalisation> parseNormalisation(std::string_view name)
{
    for (Normalisation kind :
         {Normalisation::None, Normalisation::Channels, Normalisation::Centred, Normalisation::CentredScaled})
        if (name == normalisationName(kind))
            return kind;
    if (name == "centered")
        return Normalisation::Centred;
    return std::nullopt;
}

bool isBodyCaptureSource(std::string_view sourcePath)
{
    // A window of a recording names it as "FILE [frames a–b]".
    if (const auto window = sourcePath.find(" ["); window != std::string_view::npos)
        sourcePath = sourcePath.substr(0, window);
    const auto dot = sourcePath.find_last_of('.');
    if (dot == std::string_view::npos || sourcePath.find_first_of("/\\", dot) != std::string_view::npos)
        return false;
    std::string extension(sourcePath.substr(dot + 1));
    for (char &c : extension)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return extension == "bvh" || extension == "amc" || extension == "asf" || extension == "c3d" || extension == "trc"
           || extension == "mvnx";
}

Normalisation defaultNormalisationFor(const std::vector<std::string_view> &sourcePaths)
{
    std::size_t body = 0;
    for (std::string_view path : sourcePaths)
        body += isBodyCaptureSource(path) ? 1 : 0;
    return 2 * body > sourcePaths.size() ? Normalisation::None : Normalisation::Centred;
}

void InputNormalisation::Accumulator::add(const TakeMoments &take)
{
    if (take.frames <= 0)
        return;
    const double n = double(take.frames);
    const Eigen::VectorXd within = take.centredSquares();
    if (m_takes == 0) {
        m_frames = n;
        m_mean = take.mean;
        m_squaresAbout = within;
        m_withinSquares = within;
    } else {
        if (take.channels() != m_mean.size())
            throw std::invalid_argument("takes with " + std::to_string(take.channels()) + " and "
                                        + std::to_string(m_mean.size()) + " channels cannot share a normalisation");
        const double total = m_frames + n;
        const Eigen::VectorXd delta = take.mean - m_mean;
        m_mean += delta * (n / total);
        m_squaresAbout += within + delta.cwiseProduct(delta) * (m_frames * n / total);
        m_withinSquares += within;
        m_frames = total;
    }
    ++m_takes;
}

void InputNormalisation::Accumulator::merge(const Accumulator &other)
{
    if (other.m_takes == 0)
        return;
    if (m_takes == 0) {
        *this = other;
        return;
    }
    if (other.m_mean.size() != m_mean.size())
        throw std::invalid_argument("takes with " + std::to_string(other.m_mean.size()) + " and "
                                    + std::to_string(m_mean.size()) + " channels cannot share a normalisation");
    const double total = m_frames + other.m_frames;
    const Eigen::VectorXd delta = other.m_mean - m_mean;
    m_mean += delta * (other.m_frames / total);
    m_squaresAbout += other.m_squaresAbout + delta.cwiseProduct(delta) * (m_frames * other.m_frames / total);
    m_withinSquares += other.m_withinSquares;
    m_frames = total;
    m_takes += other.m_takes;
}

InputNormalisation InputNormalisation::Accumulator::finish(Normalisation kind) const
{
    InputNormalisation result;
    result.m_kind = kind;
    if (kind == Normalisation::None)
        return result;
    if (m_takes == 0)
        throw std::invalid_argument("a normalisation needs at least one take");
    if (kind == Normalisation::Channels) {
        result.m_offset = m_mean;
        result.m_scale = inverseSpread(m_squaresAbout / m_frames, m_mean);
    } else {
        result.m_scale = inverseSpread(m_withinSquares / m_frames, m_mean);
    }
    return result;
}

InputNormalisation InputNormalisation::fromParts(Normalisation kind, Eigen::VectorXd offset, Eigen::VectorXd scale)
{
    InputNormalisation result;
    result.m_kind = kind;
    const bool wantsOffset = kind == Normalisation::Channels;
    const bool wantsScale = kind != Normalisation::None;
    if (wantsOffset != (offset.size() > 0) || wantsScale != (scale.size() > 0)
        || (wantsOffset && offset.size() != scale.size()))
        throw std::invalid_argument(std::string("the stored statistics do not fit the normalisation '")
                                    + normalisationName(kind) + "'");
    if (!offset.allFinite() || !scale.allFinite() || (scale.size() > 0 && !(scale.minCoeff() > 0)))
        throw std::invalid_argument("the stored normalisation holds a non-finite or non-positive value");
    result.m_offset = std::move(offset);
    result.m_scale = std::move(scale);
    return result;
}

void InputNormalisation::checkChannels(Eigen::Index channels) const
{
    if (m_scale.size() > 0 && channels != m_scale.size())
        throw std::invalid_argument("the take has " + std::to_string(channels)
                                    + " channels; the library's normalisation has " + std::to_string(m_scale.size()));
}

Eigen::VectorXd InputNormalisation::shift(const TakeMoments &take) const
{
    switch (m_kind) {
    case Normalisation::None: return take.mean;
    case Normalisation::Channels: return take.mean - m_offset;
    case Normalisation::Centred:
    case Normalisation::CentredScaled: break;
    }
    return {};
}

Eigen::VectorXd InputNormalisation::channelFactors(const TakeMoments &take) const
{
    return m_kind == Normalisation::CentredScaled ? takeScaledFactors(take.centredSquares(), double(take.frames))
                                                  : m_scale;
}

Eigen::VectorXd InputNormalisation::takeScaledFactors(const Eigen::VectorXd &withinSquares, double frames) const
{
    constexpr double f2 = kTakeScaleFloor * kTakeScaleFloor;
    Eigen::VectorXd factors(m_scale.size());
    for (Eigen::Index c = 0; c < factors.size(); ++c) {
        const double spread2 = withinSquares(c) / frames * m_scale(c) * m_scale(c);
        factors(c) = m_scale(c) * std::sqrt((1.0 + f2) / (spread2 + f2));
    }
    return factors;
}

Eigen::MatrixXd InputNormalisation::gram(const TakeMoments &take) const
{
    checkChannels(take.channels());
    Eigen::MatrixXd g = take.fullCentredGram();
    if (const Eigen::VectorXd s = shift(take); s.size() > 0)
        g.noalias() += double(take.frames) * s * s.transpose();
    if (m_kind == Normalisation::None)
        return g;
    const Eigen::VectorXd d = channelFactors(take);
    return d.asDiagonal() * g * d.asDiagonal();
}

Eigen::MatrixXd InputNormalisation::factor(const TakeMoments &take) const
{
    checkChannels(take.channels());
    if (!take.isThin())
        throw std::invalid_argument("only a take with fewer frames than channels keeps its centred frames");
    const Eigen::VectorXd s = shift(take);
    Eigen::MatrixXd f(take.centredFrames.rows() + (s.size() > 0 ? 1 : 0), take.channels());
    f.topRows(take.centredFrames.rows()) = take.centredFrames;
    if (s.size() > 0)
        f.bottomRows(1) = std::sqrt(double(take.frames)) * s.transpose();
    return m_kind == Normalisation::None ? f : Eigen::MatrixXd(f * channelFactors(take).asDiagonal());
}

Eigen::MatrixXd InputNormalisation::apply(const Eigen::MatrixXd &frames) const
{
    checkChannels(frames.cols());
    switch (m_kind) {
    case Normalisation::None: return frames;
    case Normalisation::Channels: return (frames.rowwise() - m_offset.transpose()) * m_scale.asDiagonal();
    case Normalisation::Centred: return (frames.rowwise() - frames.colwise().mean()) * m_scale.asDiagonal();
    case Normalisation::CentredScaled: {
        const Eigen::MatrixXd centred = frames.rowwise() - frames.colwise().mean();
        return centred
               * takeScaledFactors(centred.colwise().squaredNorm().transpose(), double(frames.rows())).asDiagonal();
    }
    }
    return frames;
}

MotionSignature InputNormalisation::signature(const TakeMoments &take) const
{
    if (take.isEmpty())
        throw std::invalid_argument("cannot decompose an empty motion matrix");
    // A take with fewer frames than channels is decomposed on the frames' side.
    const Eigen::MatrixXd square = take.isThin() ? factor(take) : gram(take);
    const double energy = take.isThin() ? square.squaredNorm() : square.trace();
    if (!(energy > 0.0))
        throw std::invalid_argument(centresEachTake() ? "the take does not move: every channel is constant"
                                                      : "the motion matrix is all zeros");
    return take.isThin() ? signatureFromFactor(square) : signatureFromGram(square);
}

} // namespace motiondex
