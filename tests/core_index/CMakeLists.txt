motiondex_add_test(core_index SOURCES tst_core_index.cpp LIBRARIES motiondex-core)
