// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "demo_library.h"

namespace motiondex {

SyntheticGestureOptions demoOptions()
{
    SyntheticGestureOptions options;
    options.classes = 8;
    options.takesPerClass = 6;
    return options;
}

int demoClassCount()
{
    return demoOptions().classes;
}

std::vector<std::pair<QString, QStringList>> demoLessons()
{
    // Half the classes each, in class order; the names are the classes' own.
    std::vector<std::pair<QString, QStringList>> lessons{{QStringLiteral("Lesson 1"), {}},
                                                         {QStringLiteral("Lesson 2"), {}}};
    for (int c = 0; c < demoClassCount(); ++c)
        lessons[c < demoClassCount() / 2 ? 0 : 1].second << QString::fromStdString(syntheticGestureName(c));
    return lessons;
}

std::vector<Take> demoLibraryTakes()
{
    std::vector<Take> takes = makeSyntheticGestureLibrary(demoOptions());
    for (std::size_t i = 0; i < takes.size(); ++i) {
        takes[i].performer = i % 2 ? "demo performer B" : "demo performer A";
        takes[i].source = "synthetic demo";
    }
    return takes;
}

Take demoReplayTake(int classIndex)
{
    // Repetition numbers far beyond takesPerClass: same class, different warp and noise.
    Take take = makeSyntheticGesture(classIndex, 1000 + classIndex, demoOptions());
    take.source = "synthetic demo replay";
    return take;
}

} // namespace motiondex
