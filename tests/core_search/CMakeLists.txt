motiondex_add_test(core_search SOURCES tst_core_search.cpp LIBRARIES motiondex-core)
