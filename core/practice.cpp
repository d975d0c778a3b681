// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "practice.h"

#include <algorithm>
#include <string>

namespace motiondex {

const char *practiceOutcomeName(PracticeOutcome outcome)
{
    switch (outcome) {
    case PracticeOutcome::Match: return "match";
    case PracticeOutcome::Wrong: return "wrong";
    case PracticeOutcome::Uncertain: return "uncertain";
    case PracticeOutcome::NoMatch: return "no-match";
    }
    return "no-match";
}

PracticeGrade gradeAttempt(const MotionIndex &index, const Eigen::MatrixXd &attempt, const std::string &target,
                           int nearest)
{
    QueryOptions options;
    options.topK = std::max(1, nearest);
    options.withTrace = false;
    // As the Record tab asks: with the DTW second opinion on the nearest takes,
    // and the targeted question with DTW's view of the target too.
    const QueryResult untargeted = index.query(attempt, options);
    options.topK = 1;
    options.targetLabel = target;
    const QueryResult targeted = index.query(attempt, options);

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
    } else if (grade.targeted.kind == VerdictKind::Uncertain) {
        grade.outcome = PracticeOutcome::Uncertain;
    }
    return grade;
}

} // namespace motiondex
