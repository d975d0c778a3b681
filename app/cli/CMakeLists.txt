add_executable(motiondex-cli main.cpp)
target_link_libraries(motiondex-cli PRIVATE motiondex-core Qt6::Core)
install(TARGETS motiondex-cli RUNTIME DESTINATION bin)
