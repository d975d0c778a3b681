motiondex_add_test(devices_report_parser
    SOURCES tst_report_parser.cpp
    LIBRARIES motiondex-devices)
