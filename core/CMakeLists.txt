# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

# motiondex-core: takes, readers, SVD features, the index, Psi, evaluation.
# C++20 + Eigen, so the GUI, the CLI and the fuzzers all link it; of Qt only Qt
# Core, privately, for the MVNX reader's XML parser (QXmlStreamReader).

set(MOTIONDEX_READER_SOURCES
    readers/asf_amc_reader.cpp
    readers/builtin_readers.cpp
    readers/bvh_reader.cpp
    readers/c3d_reader.cpp
    readers/delimited_text_reader.cpp
    readers/marker_gaps.cpp
    readers/mvnx_reader.cpp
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
    channel_difference.cpp
    delta_estimation.cpp
    dtw_distance.cpp
    dtw_input.cpp
    evaluation.cpp
    feature_space.cpp
    gait_cycles.cpp
    input_error.cpp
    input_normalisation.cpp
    interval_tree.cpp
    library_derivation.cpp
    motion_figure.cpp
    motion_segmenter.cpp
    motion_index.cpp
    motion_signature.cpp
    practice.cpp
    psi_similarity.cpp
    small_side_svd.cpp
    slot_list.cpp
    recall_tuning.cpp
    segmentation_study.cpp
    synthetic_motion.cpp
    take_loader.cpp
    take_moments.cpp
    input_limits.h
    mixed_dot.h
    take_validation.cpp
    verdict.cpp
    window_calibration.cpp
    ${MOTIONDEX_READER_SOURCES}
    ${MOTIONDEX_SKELETON_SOURCES}
)
target_include_directories(motiondex-core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/readers)
find_package(Threads REQUIRED)
target_link_libraries(motiondex-core PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_features(motiondex-core PUBLIC cxx_std_20)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
target_link_libraries(motiondex-core PRIVATE Qt6::Core)
set_target_properties(motiondex-core PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(MOTIONDEX_FUZZ)
    target_compile_options(motiondex-core PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
    target_link_options(motiondex-core PUBLIC -fsanitize=address,undefined)
endif()
