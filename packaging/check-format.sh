#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
# Checks that every C++ file (.h/.cpp) changed since a base commit is formatted
# as .clang-format says (clang-format --dry-run --Werror).
#
#   packaging/check-format.sh [BASE]   files changed between BASE and the work
#                                      tree, plus untracked ones (not ignored)
#   packaging/check-format.sh --staged the staged contents of the staged files
#                                      (what packaging/git-hooks/pre-commit runs)
#   packaging/check-format.sh --fix [BASE]  as the first form, but reformats
#                                      the files it finds in place (clang-format -i)
#
# BASE defaults to the commit in .clang-format-base: the commit from which on
# formatting is enforced. Files older than that are not reformatted wholesale;
# a file has to be formatted once it is changed. Files deleted since BASE are
# ignored. CLANG_FORMAT overrides the binary (default clang-format; the style
# is tuned for Debian 12's clang-format 14, other versions may differ a little).
#
# Exit status: 0 all formatted, 1 some file is not, 2 the check could not run.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
clang_format=${CLANG_FORMAT:-clang-format}

die() { echo "check-format: $*" >&2; exit 2; }

command -v "$clang_format" >/dev/null || die "$clang_format not found (packaging/install-deps.sh installs it)"
[ -f .clang-format ] || die "no .clang-format in $root"
version=$("$clang_format" --version | sed -n 's/.*version \([0-9][0-9]*\).*/\1/p' | head -1)
if [ "${version:-0}" != "14" ]; then
    echo "check-format: warning: the style was tuned for clang-format 14, this is $("$clang_format" --version)" >&2
fi

fix=false
if [ "${1:-}" = "--fix" ]; then
    fix=true
    shift
fi
files=()
if [ "${1:-}" = "--staged" ]; then
    mode=staged
    while IFS= read -r -d '' f; do files+=("$f"); done \
        < <(git diff --cached --name-only --diff-filter=d -z -- '*.cpp' '*.h')
else
    mode=tree
    base=${1:-}
    if [ -z "$base" ]; then
        [ -f .clang-format-base ] || die "no BASE given and no .clang-format-base"
        base=$(tr -d '[:space:]' < .clang-format-base)
    fi
    if ! git rev-parse --quiet --verify "$base^{commit}" >/dev/null; then
        # A shallow CI clone may lack the base: deepen it once, then give up loudly.
        if [ "$(git rev-parse --is-shallow-repository)" = "true" ]; then
            echo "check-format: base $base is not in this shallow clone; fetching the history" >&2
            git fetch --quiet --unshallow 2>/dev/null || true
        fi
        git rev-parse --quiet --verify "$base^{commit}" >/dev/null \
            || die "base commit $base is not in this repository (clone with full history or pass BASE)"
    fi
    while IFS= read -r -d '' f; do files+=("$f"); done \
        < <({ git diff --name-only --diff-filter=d -z "$base" -- '*.cpp' '*.h'
              git ls-files --others --exclude-standard -z -- '*.cpp' '*.h'; } | sort -zu)
fi

bad=()
for f in "${files[@]}"; do
    if [ "$mode" = staged ]; then
        git show ":$f" | "$clang_format" --dry-run --Werror --assume-filename="$f" >/dev/null 2>&1 || bad+=("$f")
    else
        [ -f "$f" ] || continue
        "$clang_format" --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
    fi
done

if [ "$mode" = staged ]; then
    what="staged C++ file(s)"
else
    what="C++ file(s) changed since ${base:0:12}"
fi
if ((${#bad[@]})) && $fix; then
    [ "$mode" = tree ] || die "--fix works on the work tree, not with --staged"
    "$clang_format" -i "${bad[@]}"
    echo "check-format: reformatted ${#bad[@]} of ${#files[@]} $what:"
    printf '  %s\n' "${bad[@]}"
    exit 0
fi
if ((${#bad[@]})); then
    echo "check-format: ${#bad[@]} of ${#files[@]} $what are not formatted:"
    for f in "${bad[@]}"; do
        echo "  $f"
    done
    echo "Fix each with:"
    for f in "${bad[@]}"; do
        echo "  clang-format -i $f"
    done
    if [ "$mode" = staged ]; then
        echo "(then git add them again)"
    else
        echo "(or all at once: packaging/check-format.sh --fix${1:+ $1})"
    fi
    exit 1
fi
echo "check-format: ${#files[@]} $what, all formatted"
