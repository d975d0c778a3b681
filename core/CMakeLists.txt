# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

# motiondex-core: takes, readers, SVD features, the index, Psi, evaluation.
# Plain C++20 + Eigen, so the GUI, the CLI and the fuzzers all link it; the one
# exception is the MVNX reader, which needs an XML parser and uses Qt Core's
# QXmlStreamReader (no widgets). Without Qt Core (a core-only or fuzz build on
# a machine without qt6-base-dev) it is left out and .mvnx files are unknown.

set(MOTIONDEX_READER_SOURCES
    readers/asf_amc_reader.cpp
    readers/builtin_readers.cpp
    readers/bvh_reader.cpp
    readers/c3d_reader.cpp
    readers/delimited_text_reader.cpp
    readers/marker_gaps.cpp
    readers/reader_registry.cpp
    readers/reader_support.cpp
    readers/trc_reader.cpp
)

# Joint hierarchies, forward kinematics and body normalisation (BVH, ASF/AMC).
set(MOTIONDEX_SKELETON_SOURCES
    skeleton/body_normalisation.cpp
    skeleton/skeleton.cpp
)

add_library(motiondex-core STATIC
    candidate_filter.cpp
    delta_estimation.cpp
    evaluation.cpp
    feature_space.cpp
    input_error.cpp
    input_normalisation.cpp
    interval_tree.cpp
    library_derivation.cpp
    motion_index.cpp
    motion_signature.cpp
    small_side_svd.cpp
    psi_similarity.cpp
    recall_tuning.cpp
    synthetic_motion.cpp
    take_loader.cpp
    take_moments.cpp
    input_limits.h
    take_validation.cpp
    verdict.cpp
    ${MOTIONDEX_READER_SOURCES}
    ${MOTIONDEX_SKELETON_SOURCES}
)
target_include_directories(motiondex-core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/readers)
find_package(Threads REQUIRED)
target_link_libraries(motiondex-core PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_features(motiondex-core PUBLIC cxx_std_20)

find_package(Qt6 6.4 COMPONENTS Core)
if(Qt6Core_FOUND)
    target_sources(motiondex-core PRIVATE readers/mvnx_reader.cpp)
    target_link_libraries(motiondex-core PRIVATE Qt6::Core)
    # Only the registration needs to know (a target-wide definition would rebuild all of core).
    set_source_files_properties(readers/builtin_readers.cpp PROPERTIES COMPILE_DEFINITIONS MOTIONDEX_HAVE_MVNX=1)
    set(MOTIONDEX_HAVE_MVNX ON PARENT_SCOPE) # tests/fuzz builds fuzz_mvnx_reader then
else()
    message(WARNING "Qt6 Core not found (Debian: qt6-base-dev): the MVNX reader is not built")
endif()
set_target_properties(motiondex-core PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(MOTIONDEX_FUZZ)
    target_compile_options(motiondex-core PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
    target_link_options(motiondex-core PUBLIC -fsanitize=address,undefined)
endif()
