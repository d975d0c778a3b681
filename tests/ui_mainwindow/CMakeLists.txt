motiondex_add_test(ui_mainwindow SOURCES tst_ui_mainwindow.cpp LIBRARIES motiondex-ui)
