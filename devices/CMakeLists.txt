# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

# motiondex-devices: motion sources (HID gloves through hidapi, take replay).
# Qt Core + the core library only: no widgets, so the CLI can record too.

add_library(motiondex-devices STATIC
    calibration.cpp calibration.h
    call_inbox.cpp call_inbox.h
    device_profile.cpp device_profile.h
    device_monitor.cpp device_monitor.h
    device_profiles.qrc
    hid_device_info.cpp hid_device_info.h
    hid_glove_source.cpp hid_glove_source.h
    hid_transport.h
    hidapi_transport.cpp hidapi_transport.h
    motion_source.cpp motion_source.h
    rate_meter.cpp rate_meter.h
    replay_source.cpp replay_source.h
    report_decoder.cpp report_decoder.h
    report_descriptor_parser.cpp report_descriptor_parser.h
    sample_buffer.cpp sample_buffer.h
    sysfs_report_descriptor.cpp sysfs_report_descriptor.h
    timed_frame.cpp timed_frame.h
)
target_include_directories(motiondex-devices PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motiondex-devices
    PUBLIC Qt6::Core motiondex-core
    PRIVATE Qt6::Concurrent PkgConfig::HIDAPI)
set_target_properties(motiondex-devices PROPERTIES POSITION_INDEPENDENT_CODE ON)

# DeviceMonitor hears hot-plug through a udev monitor; without libudev it
# falls back to its periodic rescan alone. GLOBAL: the static library passes
# the link dependency on to targets in other folders (tests, app).
pkg_check_modules(LIBUDEV IMPORTED_TARGET GLOBAL libudev)
if(LIBUDEV_FOUND)
    target_link_libraries(motiondex-devices PRIVATE PkgConfig::LIBUDEV)
    target_compile_definitions(motiondex-devices PRIVATE MOTIONDEX_HAVE_LIBUDEV)
else()
    message(STATUS "libudev not found (Debian: libudev-dev): DeviceMonitor rescans periodically only")
endif()

add_executable(motiondex-devices-bench bench/devices_bench.cpp)
target_link_libraries(motiondex-devices-bench PRIVATE motiondex-devices Qt6::Core)

# The profiles are compiled in (device_profiles.qrc); the installed copies are
# templates for users writing their own (see README.md).
install(FILES
    ${CMAKE_SOURCE_DIR}/resources/devices/p5-glove.json
    ${CMAKE_SOURCE_DIR}/resources/devices/generic-hid-joystick.json
    DESTINATION share/motiondex/devices)
# The udev rule is installed by packaging/CMakeLists.txt.
