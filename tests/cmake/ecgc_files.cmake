# The readers of every non-.grm ECG file kind and the project loader (ecgc/src/parse_*.cpp,
# ecgc/src/load.cpp). Tests against the ICSI grammars skip when ../shared is absent.
construe_add_test(test_ecgc_files
  SOURCES test_ecgc_files.cpp test_ecgc_files_morph.cpp test_ecgc_files_prefs.cpp
          test_ecgc_files_load.cpp test_ecgc_files_golden.cpp test_ecgc_files_icsi.cpp
  LIBS ecgc_lib)
