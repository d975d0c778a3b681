// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "gait_cycles.h"
#include "readers/take_reader.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace motiondex {

enum class LabelSource {
    FileName, // file name without extension and trailing take number ("hello-2.tsd" -> "hello")
    Folder    // the parent folder's name (HDM05 classes)
};

// "hello-2" -> "hello", "walk_012" -> "walk", "change_mind_-1" -> "change_mind", "jump" -> "jump".
std::string labelFromFileName(const std::filesystem::path &file);
std::string labelFor(const std::filesystem::path &file, LabelSource source);

struct LoadFailure
{
    std::string file;
    std::string reason; // the InputError message: file, place and reason
};

struct LoadedLibrary
{
    std::vector<Take> takes;
    std::vector<LoadFailure> failures;
};

struct LoadOptions
{
    ReadOptions read;
    LabelSource labelSource = LabelSource::FileName;
    std::map<std::string, std::string> labelAliases; // e.g. Auslan tctodd1 "her" -> "his_hers"
};

// The label loadTake gives `file` (its name or folder, then the aliases),
// known without reading it.
std::string labelFor(const std::filesystem::path &file, const LoadOptions &options);

// Every file under `root` (recursively, in path order) that a reader claims by
// extension. A file that fails does not stop the rest: it is listed in failures.
LoadedLibrary loadTakes(const std::filesystem::path &root, const LoadOptions &options = {});

// One file, labelled as loadTakes would; throws InputError.
Take loadTake(const std::filesystem::path &file, const LoadOptions &options = {});

// Cuts a long recording (a HuGaDB walk) into takes of `window` frames every
// `hop` frames; a shorter tail is dropped. Each window keeps the label and
// performer, and its source names the frames ("walk.txt [frames 129–256]").
std::vector<Take> cutIntoWindows(const Take &take, int window, int hop);
// The frames those windows cover, for a recording of `frames` frames.
std::vector<FrameSpan> windowSpans(Eigen::Index frames, int window, int hop);

// Cuts a walk into its gait cycles (findGaitCycles), one take per stride,
// named as windows are; none when the recording does not repeat like a walk.
std::vector<Take> cutIntoGaitCycles(const Take &take);

} // namespace motiondex
