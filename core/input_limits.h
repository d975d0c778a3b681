// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

namespace motiondex::limits {

// What a take's values must satisfy for its signature to be computable in
// double precision. The signature decomposes MᵀM, whose entries are sums of
// products of two values over the frames: magnitudes above 1e100 overflow
// those sums (≈1e308) once a take has more than ~1e8 values, and a take whose
// largest magnitude is below 1e-100 squares to zero or to denormals. Real
// recordings (millimetres, degrees, raw sensor counts, volts) are many orders
// of magnitude inside both. A take outside them is refused at load, naming the
// file, the value and the limit, instead of failing later in the index.
inline constexpr double kMaxAbsValue = 1e100;
inline constexpr double kMinPeakAbsValue = 1e-100;

// Attributes (channels) of one take. A data glove has 5–30, a body capture a
// few hundred (C3D: 3 per marker; BVH/ASF: 3 per joint), so 10,000 is far
// beyond any real recording; each attribute costs the signature O(frames)
// and the moments O(attributes) per attribute. Checked while a file's header
// is read, before the frames are allocated.
inline constexpr std::size_t kMaxAttributes = 10000;

// Length of one name (channel, joint, label) in bytes. Names are copied into
// derived names (a BVH End Site is named after its joint), so an unbounded
// name in a small file multiplies into gigabytes.
inline constexpr std::size_t kMaxNameLength = 1024;

// Values (frames × attributes) of one take, at load and after resampling:
// 2^25 doubles are 256 MiB. That is 4 hours of a 22-channel glove at 100 Hz,
// or 3 hours of 30 body markers (90 attributes) at 100 Hz; a longer recording
// is cut before it is imported.
inline constexpr double kMaxValuesPerTake = double(1 << 25);

// Frame rates a recording can have: one frame per 100 s to a million frames
// per second. Outside that a header is damaged or hostile (a BVH Frame Time of
// 1e6 s, a C3D POINT:RATE of 1/33000), and resampling such a take would make
// millions of frames from a few.
inline constexpr double kMinFrameRate = 0.01;
inline constexpr double kMaxFrameRate = 1e6;

// Size of a take file read into memory. The readers parse a file held whole
// in memory; the largest real takes here (HDM05 C3D) are tens of MB. A file
// past this is refused before it is read (a 2 GiB sparse file took 2 GiB).
inline constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t(512) << 20;

// Length of one line of a text take (delimited text, BVH, ASF/AMC). The
// longest real line is a header of kMaxAttributes names of kMaxNameLength
// bytes (10 MiB); a frame of 10,000 numbers is a few hundred KB. Checked, with
// the absence of NUL bytes, by a streaming pass over the file before it is
// read whole, so a 500 MB file of one line or of zeros (a sparse file) is
// refused after reading a few MiB, not after holding all of it.
inline constexpr std::size_t kMaxLineBytes = std::size_t(16) << 20;

// A HID device: input channels of one profile (gloves have 5–30, gamepads a
// few dozen), the bytes of one report (what HidGloveSource reads at a time),
// and the scale and offset a profile may give a channel (32-bit raw values
// times 1e12 stay far inside kMaxAbsValue).
inline constexpr std::size_t kMaxDeviceChannels = 1024;
inline constexpr std::size_t kMaxReportBytes = 4096;
inline constexpr double kMaxChannelScale = 1e12;

// Whether `rate` (frames or samples per second, as a file gives it) is
// within kMinFrameRate–kMaxFrameRate; if not, why (for an InputError). NaN
// fails both comparisons and is refused too. One wording for every reader.
inline std::string frameRateRefusal(double rate)
{
    if (rate >= kMinFrameRate && rate <= kMaxFrameRate)
        return {};
    return "the rate " + std::to_string(rate) + " per second is outside the " + std::to_string(kMinFrameRate) + "–"
           + std::to_string(kMaxFrameRate) + " a recording can have";
}

// Whether a take of `frames` × `columns` values stays within kMaxValuesPerTake;
// if not, why (for an InputError). Readers check it before a frame's values
// are stored, so a file of more values fails before it fills memory (a
// 400 MB CSV of two columns took 3.5 GiB and 30 s).
inline std::string valuesRefusal(double frames, double columns)
{
    if (frames * columns <= kMaxValuesPerTake)
        return {};
    return "more than " + std::to_string(std::int64_t(kMaxValuesPerTake / std::max(columns, 1.0))) + " frames of "
           + std::to_string(std::int64_t(columns)) + " values: more than the limit of "
           + std::to_string(std::int64_t(kMaxValuesPerTake)) + " values per take; cut the recording into takes";
}

// Whether resampling `frames` × `columns` values from `fromRate` to `toRate`
// stays within kMaxValuesPerTake; if not, why (for an InputError).
inline std::string resampleRefusal(std::int64_t frames, std::int64_t columns, double fromRate, double toRate)
{
    const double made = double(frames - 1) * toRate / fromRate + 1;
    if (!std::isnan(made) && made * double(columns) <= kMaxValuesPerTake)
        return {};
    return "resampling from " + std::to_string(fromRate) + " to " + std::to_string(toRate) + " frames/s would make "
           + std::to_string(made) + " frames of " + std::to_string(columns) + " values, more than the limit of "
           + std::to_string(std::int64_t(kMaxValuesPerTake)) + " values per take";
}

} // namespace motiondex::limits
