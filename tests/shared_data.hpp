// Tests that read ../shared (the patient data and references nobody here made): where the whole
// folder is absent the test skips with the message tests/expected_skips.txt declares; where the
// folder is there but lacks the file, the test fails (a skip would hide a broken set-up).
#pragma once
#include <gtest/gtest.h>

#include <filesystem>

/// The test needs `file` (a file or folder under VALVESPH_SHARED_DIR); use in a TEST body or a
/// void helper.
#define VALVESPH_NEED_SHARED(file)                                                            \
  do {                                                                                        \
    const std::filesystem::path vsph_need_ = (file);                                          \
    if (!std::filesystem::exists(vsph_need_)) {                                               \
      if (std::filesystem::is_directory(VALVESPH_SHARED_DIR))                                 \
        FAIL() << vsph_need_.string() << " is missing, though " << VALVESPH_SHARED_DIR        \
               << " is there";                                                                \
      GTEST_SKIP() << "../shared is absent (" << VALVESPH_SHARED_DIR << "): this test needs " \
                   << vsph_need_.string();                                                    \
    }                                                                                         \
  } while (0)
