add_executable(motiondex main.cpp)
target_link_libraries(motiondex PRIVATE motiondex-ui)
install(TARGETS motiondex RUNTIME DESTINATION bin)
