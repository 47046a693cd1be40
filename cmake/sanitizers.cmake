# Sanitizer builds, each in a build tree of its own (scripts/build.sh asan|fuzz|tsan). The flags go
# on formsim_warnings, which every formsim library, test and harness links privately, so each of
# them is compiled with the same instrumentation; system libraries (Box2D, HDF5, yaml-cpp) are not.
option(FORMSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FORMSIM_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only; ASan + UBSan)" OFF)
option(FORMSIM_TSAN "Build with ThreadSanitizer (for the sweep tests)" OFF)

if((FORMSIM_SANITIZE AND FORMSIM_TSAN) OR (FORMSIM_FUZZ AND FORMSIM_TSAN))
  message(FATAL_ERROR "ThreadSanitizer cannot be combined with AddressSanitizer")
endif()

set(formsim_asan_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined
                       -fno-omit-frame-pointer)
if(FORMSIM_SANITIZE)
  target_compile_options(formsim_warnings INTERFACE ${formsim_asan_flags})
  target_link_options(formsim_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(FORMSIM_FUZZ)
  # libFuzzer ships with clang only (Debian: clang-14 + libfuzzer-14-dev).
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FORMSIM_FUZZ=ON needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  # fuzzer-no-link adds the coverage instrumentation libFuzzer steers by to every formsim
  # library; only the harness executables link libFuzzer itself (tests/fuzz).
  target_compile_options(formsim_warnings INTERFACE ${formsim_asan_flags}
                                                    -fsanitize=fuzzer-no-link)
  target_link_options(formsim_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(FORMSIM_TSAN)
  target_compile_options(formsim_warnings INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(formsim_warnings INTERFACE -fsanitize=thread)
endif()
