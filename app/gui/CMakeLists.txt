# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

# The desktop application: main() and what only the executable needs (the
# benchmark, the screenshots); everything else is in motiondex-ui.
add_executable(motiondex main.cpp benchmark.cpp benchmark.h screenshots.cpp screenshots.h)
target_link_libraries(motiondex PRIVATE motiondex-ui)
target_compile_definitions(motiondex PRIVATE MOTIONDEX_VERSION="${PROJECT_VERSION}")
install(TARGETS motiondex RUNTIME DESTINATION bin)
