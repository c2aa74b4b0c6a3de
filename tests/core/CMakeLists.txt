blast_add_catch_test(test_core_io SOURCES InputNodeTest.cpp OutputGridTest.cpp HistoryFileTest.cpp OutputLockTest.cpp RestartFileTest.cpp
                     LIBS blastfdem::io LABELS core)
blast_add_catch_test(test_core_progress SOURCES ProgressTest.cpp LIBS blastfdem::core LABELS core)
