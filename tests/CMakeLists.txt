# One folder per suite; each is a QTest executable registered with CTest.
set(MOTIONDEX_TEST_COMMON ${CMAKE_CURRENT_SOURCE_DIR}/common)
function(motiondex_add_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
    add_executable(tst_${name} ${ARG_SOURCES})
    target_link_libraries(tst_${name} PRIVATE Qt6::Test ${ARG_LIBRARIES})
    target_compile_definitions(tst_${name} PRIVATE MOTIONDEX_SHARED_DATA="${MOTIONDEX_SHARED_DATA}")
    target_include_directories(tst_${name} PRIVATE ${MOTIONDEX_TEST_COMMON})
    add_test(NAME ${name} COMMAND tst_${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt
       AND NOT dir STREQUAL "fuzz")
        add_subdirectory(${dir})
    endif()
endforeach()
