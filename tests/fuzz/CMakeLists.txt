# Hostile input to the case loader.
#
# Always: cli.hostile_input runs `slamsph check` on every file in tests/cases/hostile (works with
# any compiler).
# With -DSLAMSPH_FUZZ=ON and clang: the libFuzzer target slamsph_case_fuzz and the ctest
# fuzz.case_loader, which fuzzes it for 60 s from a seed corpus (shipped cases + hostile files).

add_test(NAME cli.hostile_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/../cli/hostile_input.sh $<TARGET_FILE:slamsph>
                 ${CMAKE_CURRENT_SOURCE_DIR}/../cases/hostile)
set_tests_properties(cli.hostile_input PROPERTIES LABELS cli)

option(SLAMSPH_FUZZ "Build the libFuzzer target for the case loader (clang only)" OFF)
if(NOT SLAMSPH_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "SLAMSPH_FUZZ needs clang (libFuzzer); the fuzz target is not built")
  return()
endif()

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)

# The loader's own sources (those of slamsph_core under src/slamsph/case/) are compiled into the
# target as well, so that they are instrumented: otherwise libFuzzer would see coverage of the
# harness only, and ASan/UBSan would not check the loader. slamsph_core still provides the rest
# (describe_case and the scene); its copies of these objects are then not pulled from the archive.
# The TOML parser itself is Debian's toml++ shared library, as in slamsph, so it is not instrumented
# (toml++ 3.3.0 has known UBSan reports of its own: marzer/tomlplusplus#190, #295, PR #276).
get_target_property(core_sources slamsph_core SOURCES)
set(loader_sources)
foreach(source IN LISTS core_sources)
  if(source MATCHES "src/slamsph/case/.*\\.cpp$")
    if(NOT IS_ABSOLUTE "${source}")
      set(source "${PROJECT_SOURCE_DIR}/${source}")
    endif()
    list(APPEND loader_sources "${source}")
  endif()
endforeach()

add_executable(slamsph_case_fuzz case_fuzz.cpp ${loader_sources})
target_link_libraries(slamsph_case_fuzz PRIVATE slamsph_core)
target_compile_options(slamsph_case_fuzz PRIVATE ${fuzz_flags})
target_link_options(slamsph_case_fuzz PRIVATE ${fuzz_flags})

# Seed corpus: copied into the build folder (libFuzzer adds the inputs it finds to it, and the
# source tree must stay untouched). configure_file re-copies a seed whenever it changes.
set(corpus ${CMAKE_CURRENT_BINARY_DIR}/case_corpus)
file(GLOB shipped_seeds CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.toml)
file(GLOB hostile_seeds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../cases/hostile/*.toml)
foreach(seed IN LISTS shipped_seeds)
  get_filename_component(name ${seed} NAME)
  configure_file(${seed} ${corpus}/shipped_${name} COPYONLY)
endforeach()
foreach(seed IN LISTS hostile_seeds)
  get_filename_component(name ${seed} NAME)
  configure_file(${seed} ${corpus}/hostile_${name} COPYONLY)
endforeach()

# Crash reproducers (crash-*, timeout-*, oom-*) are written to fuzz_artifacts/.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz_artifacts)
add_test(NAME fuzz.case_loader
         COMMAND slamsph_case_fuzz -max_total_time=60 -timeout=10 -rss_limit_mb=2048
                 -dict=${CMAKE_CURRENT_SOURCE_DIR}/case_fuzz.dict
                 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/fuzz_artifacts/ ${corpus})
set_tests_properties(fuzz.case_loader PROPERTIES LABELS fuzz TIMEOUT 300)
