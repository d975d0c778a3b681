// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "library_derivation.h"

#include "parallel_for.h"

#include <chrono>
#include <mutex>

namespace motiondex {

namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

constexpr std::size_t kBlock = 256;

} // namespace

DerivationResult deriveIndex(const DerivationInput &input, const IndexParams &params, unsigned threads)
{
    checkIndexParams(params);
    DerivationResult result;

    auto start = std::chrono::steady_clock::now();
    const std::size_t blocks = (input.count + kBlock - 1) / kBlock;
    std::vector<InputNormalisation::Accumulator> partial(blocks);
    if (params.normalisation != Normalisation::None) {
        parallelFor(
            blocks,
            [&](std::size_t b) {
                for (std::size_t i = b * kBlock; i < std::min(input.count, (b + 1) * kBlock); ++i) {
                    const TakeMoments m = input.moments(i);
                    if (!m.isEmpty())
                        partial[b].add(m);
                }
            },
            threads, 1);
    }
    InputNormalisation::Accumulator total;
    for (const auto &p : partial)
        total.merge(p);
    const InputNormalisation normalisation = params.normalisation == Normalisation::None || total.takes() == 0
                                                 ? InputNormalisation()
                                                 : total.finish(params.normalisation);
    result.statisticsMs = millisecondsSince(start);

    start = std::chrono::steady_clock::now();
    // Every take's profile straight into the flat arrays the index keeps, at
    // its own position; takes without a signature leave a hole, closed below.
    Eigen::Index n = 0;
    for (std::size_t i = 0; i < input.count && n == 0; ++i)
        n = input.moments(i).channels();
    const int k = int(std::min<Eigen::Index>(std::max(1, params.psiK), std::max<Eigen::Index>(n, 1)));
    const std::size_t stride = std::size_t(n) * std::size_t(k);
    IndexedTakes takes;
    takes.attributes = n;
    takes.k = k;
    takes.firstVectors.resize(input.count * std::size_t(n));
    takes.psiVectors.resize(input.count * stride);
    takes.psiWeights.resize(input.count * std::size_t(k));
    std::vector<std::string> failures(input.count);
    std::vector<char> ok(input.count, 0);
    parallelFor(
        input.count,
        [&](std::size_t i) {
            try {
                const TakeMoments m = input.moments(i);
                if (m.isEmpty()) {
                    failures[i] = "the take has no frames";
                    return;
                }
                if (m.channels() != n) {
                    failures[i] = "the take has " + std::to_string(m.channels()) + " channels; the library has "
                                  + std::to_string(n);
                    return;
                }
                const PsiProfile profile = PsiProfile::fromSignature(normalisation.signature(m), k);
                std::copy_n(profile.vectors.data(), n, takes.firstVectors.begin() + std::ptrdiff_t(i * std::size_t(n)));
                std::copy_n(profile.vectors.data(), stride, takes.psiVectors.begin() + std::ptrdiff_t(i * stride));
                std::copy_n(profile.weights.data(), k, takes.psiWeights.begin() + std::ptrdiff_t(i * std::size_t(k)));
                ok[i] = 1;
            } catch (const std::invalid_argument &error) {
                failures[i] = error.what();
            }
        },
        threads);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < input.count; ++i) {
        if (!ok[i]) {
            result.unindexed.emplace_back(i, failures[i]);
            continue;
        }
        if (kept != i) {
            std::copy_n(takes.firstVectors.begin() + std::ptrdiff_t(i * std::size_t(n)), n,
                        takes.firstVectors.begin() + std::ptrdiff_t(kept * std::size_t(n)));
            std::copy_n(takes.psiVectors.begin() + std::ptrdiff_t(i * stride), stride,
                        takes.psiVectors.begin() + std::ptrdiff_t(kept * stride));
            std::copy_n(takes.psiWeights.begin() + std::ptrdiff_t(i * std::size_t(k)), k,
                        takes.psiWeights.begin() + std::ptrdiff_t(kept * std::size_t(k)));
        }
        takes.ids.push_back(input.id(i));
        takes.labels.push_back(input.label(i));
        takes.groups.push_back(input.group ? input.group(i) : std::string());
        if (input.frames && params.secondOpinionReadsFrames())
            takes.frames.push_back(input.frames(i));
        ++kept;
    }
    takes.firstVectors.resize(kept * std::size_t(n));
    takes.psiVectors.resize(kept * stride);
    takes.psiWeights.resize(kept * std::size_t(k));
    if (kept < input.count - input.count / 10) { // worth a copy only when much was dropped
        takes.firstVectors.shrink_to_fit();
        takes.psiVectors.shrink_to_fit();
        takes.psiWeights.shrink_to_fit();
    }
    result.signaturesMs = millisecondsSince(start);

    start = std::chrono::steady_clock::now();
    result.index = MotionIndex::build(std::move(takes), params, normalisation, threads);
    result.buildMs = millisecondsSince(start);
    return result;
}

} // namespace motiondex
