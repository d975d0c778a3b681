// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "practice.h"

#include "take_moments.h"

#include <algorithm>
#include <string>

namespace motiondex {

const char *practiceOutcomeName(PracticeOutcome outcome)
{
    switch (outcome) {
    case PracticeOutcome::Match: return "match";
    case PracticeOutcome::Wrong: return "wrong";
    case PracticeOutcome::NoMatch: return "no-match";
    }
    return "no-match";
}

PracticeGrade gradeAttempt(const MotionIndex &index, const TakeMoments &attempt, const std::string &target, int nearest)
{
    const PsiProfile profile = index.describe(attempt);
    QueryOptions options;
    options.topK = std::max(1, nearest);
    options.withTrace = false;
    const QueryResult untargeted = index.query(profile, options);
    options.topK = 1;
    options.targetLabel = target;
    const QueryResult targeted = index.query(profile, options);

    PracticeGrade grade;
    grade.target = target;
    grade.best = untargeted.verdict;
    grade.targeted = targeted.verdict;
    grade.nearest = untargeted.matches;
    if (grade.targeted.kind == VerdictKind::Match) {
        grade.outcome = PracticeOutcome::Match;
        grade.matchedLabel = target;
    } else if (grade.best.kind == VerdictKind::Match && grade.best.label != target) {
        grade.outcome = PracticeOutcome::Wrong;
        grade.matchedLabel = grade.best.label;
    }
    return grade;
}

} // namespace motiondex
