# Concurrency: the thread-safety promises of README "Threads", run by every build and, under
# ThreadSanitizer, by the tsan preset (label "threads").
polycone_add_test(test_concurrency test_concurrency.cpp LABELS threads)
target_compile_definitions(test_concurrency PRIVATE POLYCONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
