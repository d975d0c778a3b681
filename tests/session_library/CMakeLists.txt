# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(session_library SOURCES tst_session_library.cpp LIBRARIES motiondex-session)

# The session's library contract against a library on PostgreSQL: every test
# that is not about SQLite files (a hand-made version-1 file, foreign files)
# runs with server libraries. Named outside the tsan preset's ^session_ filter:
# it has not been run under TSan yet.
motiondex_add_postgresql_run(postgresql_session_library session_library
         batchedImportsGiveTheIndexOfOneImport indexIsRederivedAsTheLibraryGrows
         openingIsNotUpToDateBeforeTheDerivation anotherChannelLayoutIsRefused cancelledQueuedImportImportsNothing
         removedTakesComeBackUnderTheirIds parametersBelongToTheLibrary bodyCaptureLibraryKeepsRawValues
         damagedBlobIsNotIndexed switchingLibrariesLeavesNothingBehind lessonsBelongToTheLibrary queryAnswerIsExported)
