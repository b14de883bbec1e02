# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.24) # $<LINK_LIBRARY:WHOLE_ARCHIVE> of the layer checks
project(slewlife VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SLEWLIFE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SLEWLIFE_FUZZ "Build the libFuzzer targets (clang)" OFF)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf)
pkg_check_modules(PANGO REQUIRED IMPORTED_TARGET pangocairo)
pkg_check_modules(GLIB REQUIRED IMPORTED_TARGET glib-2.0)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5) # measured histories (src/input/measured_hdf5.c): Debian libhdf5-dev

add_compile_options(-Wall -Wextra)
add_compile_definitions(_POSIX_C_SOURCE=200809L SLEWLIFE_VERSION="${PROJECT_VERSION}")
if(SLEWLIFE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # -O2 in the Debug build (make sanitize), within what clang's AddressSanitizer manual advises ("to
  # get a reasonable performance add -O1 or higher"): the same checks on every access that is left,
  # the asserts kept (NDEBUG unset); at -O0 the sanitizer pass of make test took 789 s of its 15
  # minutes; -O2 against -O1 (issue 25, CPU time side by side): the shipped cases' runs 12.8 s
  # against 17.2, the soft-sector case 5.3 against 7.4, test_state 77.0 against 96.2; the build
  # itself 162 s of CPU against 95 (and a -Wformat-truncation warning in sweep_report.c that -O1 did not see)
  add_compile_options($<$<CONFIG:Debug>:-O2>)
endif()
if(SLEWLIFE_FUZZ)
  # the whole library carries libFuzzer's coverage (and ASan/UBSan), not only the harnesses;
  # -O1 as fuzzing builds usually are (the Debug build keeps the invariants, NDEBUG unset): at -O0
  # one whole run with its report took 4 s, near the per-input timeout on a loaded machine; the
  # flexible rings' dense linear algebra without the coverage callbacks (tests/fuzz/coverage-ignore.txt)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -O1
                      -fsanitize-coverage-ignorelist=${CMAKE_SOURCE_DIR}/tests/fuzz/coverage-ignore.txt)
  add_link_options(-fsanitize=address,undefined)
endif()

# Standards data are compiled into the program (generated sources in the build tree), so
# slewlife runs from any folder.  slewlife_embed(FILE SYMBOL) makes SYMBOL[] = FILE's text.
function(slewlife_embed file symbol)
  set(path ${CMAKE_SOURCE_DIR}/${file})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
  file(READ ${path} hex HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," hex "${hex}")
  file(WRITE ${CMAKE_BINARY_DIR}/generated/${symbol}.c
       "/* generated from ${file} by CMakeLists.txt: do not edit */\n"
       "const char ${symbol}[] = {${hex} 0x00};\n")
endfunction()
slewlife_embed(standards/dutycycle.xsd sl_dutycycle_xsd_text)
slewlife_embed(standards/sn-curves.csv sl_standard_sn_curves)
slewlife_embed(standards/iso281-thrust-ball-fc.csv sl_standard_iso281_fc)
slewlife_embed(standards/iso76-thrust-ball-f0.csv sl_standard_iso76_f0)
slewlife_embed(standards/iso281-ec.csv sl_standard_iso281_ec)
slewlife_embed(standards/agma925-pressure-viscosity.csv sl_standard_agma925)
slewlife_embed(standards/maker-static-rules.csv sl_standard_maker_rules)
slewlife_embed(standards/plausibility.csv sl_standard_plausibility)
slewlife_embed(standards/soil-classes.csv sl_standard_soil_classes)

# The pipeline's stages, bottom to top.  Each folder of src/ is one stage, built as a static
# library whose interface is the header named after the folder, and linked only to the stages
# below it (DEPENDS), so data flow one way:
#   base -> kernel -> rainflow, bearing, lubrication, fatigue -> input -> analysis -> present -> cli
# The layer check: each stage is also linked whole as a shared object against its DEPENDS
# alone with no undefined symbol allowed, so a call up the pipeline (or into a stage not
# declared) fails to link.  (Not in the sanitizer and fuzzing builds, whose runtimes only an
# executable provides.)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
file(WRITE ${CMAKE_BINARY_DIR}/generated/layer.c "/* generated: the empty source of the layer checks */\n")
set(generated ${CMAKE_BINARY_DIR}/generated)
function(slewlife_stage name)
  cmake_parse_arguments(S "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(slewlife_${name} STATIC ${S_SOURCES})
  target_include_directories(slewlife_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src/${name}>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(slewlife_${name} PUBLIC ${S_DEPENDS})
  if(NOT SLEWLIFE_SANITIZE AND NOT SLEWLIFE_FUZZ)
    add_library(slewlife_${name}_layer_check SHARED ${CMAKE_BINARY_DIR}/generated/layer.c)
    target_link_libraries(slewlife_${name}_layer_check PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,slewlife_${name}>"
                          ${S_DEPENDS})
    target_link_options(slewlife_${name}_layer_check PRIVATE -Wl,--no-undefined)
  endif()
endfunction()

slewlife_stage(base SOURCES src/base/status.c src/base/output.c src/base/numfmt.c src/base/numparse.c
               src/base/sha256.c src/base/table.c src/base/trace.c src/base/xsum.c src/base/progress.c src/base/units.c src/base/isa.c
               DEPENDS PkgConfig::GLIB m)
slewlife_stage(kernel SOURCES src/kernel/motion.c src/kernel/ringload.c src/kernel/ringload_avx2.c
               src/kernel/ringload_avx512.c src/kernel/signals.c src/kernel/soil.c DEPENDS slewlife_base m)
# the lane kernels of the batches, each for its instruction set (chosen at run time); no
# fused multiply-add anywhere in the kernels, so that every lane equals the scalar kernel
set_property(SOURCE src/kernel/motion.c src/kernel/ringload.c src/kernel/ringload_avx2.c src/kernel/ringload_avx512.c
             APPEND PROPERTY COMPILE_OPTIONS -ffp-contract=off)
# the raceway's energy evaluation has an AVX2 copy (target_clones): no FMA, so that both give the same bits
set_property(SOURCE src/bearing/raceway.c APPEND PROPERTY COMPILE_OPTIONS -ffp-contract=off)
# and so have the roller's slice roots (ninth_roots): no FMA either
set_property(SOURCE src/bearing/roller.c APPEND PROPERTY COMPILE_OPTIONS -ffp-contract=off)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set_property(SOURCE src/kernel/ringload_avx2.c APPEND PROPERTY COMPILE_OPTIONS -mavx2)
  set_property(SOURCE src/kernel/ringload_avx512.c APPEND PROPERTY COMPILE_OPTIONS -mavx512f)
endif()
# rainflow stands on its own (its header depends on nothing else in slewlife)
slewlife_stage(rainflow SOURCES src/rainflow/rainflow.c DEPENDS m)
slewlife_stage(bearing SOURCES src/bearing/bearing.c src/bearing/bolt.c src/bearing/raceway.c src/bearing/roller.c src/bearing/roller_static.c
               src/bearing/ring.c
               ${generated}/sl_standard_iso281_fc.c ${generated}/sl_standard_iso76_f0.c
               ${generated}/sl_standard_maker_rules.c DEPENDS slewlife_rainflow slewlife_base m)
slewlife_stage(lubrication SOURCES src/lubrication/lubrication.c ${generated}/sl_standard_iso281_ec.c
               ${generated}/sl_standard_agma925.c DEPENDS slewlife_base m)
# the raceway's square roots vectorize only without errno (no caller reads it: raceway.h), and the
# bound's per-contact terms (eps_terms) only without trapping math (selects of a compare; no
# caller reads the floating-point flags); neither changes a figure.  APPEND: keeps -ffp-contract=off
set_property(SOURCE src/bearing/raceway.c APPEND PROPERTY COMPILE_OPTIONS -fno-math-errno -fno-trapping-math)
slewlife_stage(fatigue SOURCES src/fatigue/fatigue.c src/fatigue/turning.c ${generated}/sl_standard_sn_curves.c
               DEPENDS slewlife_rainflow slewlife_base m)
slewlife_stage(input SOURCES src/input/dutycycle.c src/input/dutycycle_xml.c src/input/dutycycle_sizing.c
               src/input/dutycycle_raceway.c src/input/dutycycle_structure.c
               src/input/dutycycle_cases.c src/input/series.c ${generated}/sl_dutycycle_xsd_text.c
               src/input/measured.c src/input/measured_hdf5.c src/input/dutycycle_measured.c
               src/input/dutycycle_hydraulics.c src/input/dutycycle_plausible.c src/input/plausibility.c
               src/input/dutycycle_soil.c ${generated}/sl_standard_plausibility.c ${generated}/sl_standard_soil_classes.c
               DEPENDS slewlife_bearing slewlife_lubrication slewlife_fatigue slewlife_kernel slewlife_base
                       PkgConfig::LIBXML2 PkgConfig::HDF5 m)
slewlife_stage(analysis SOURCES src/analysis/analysis.c src/analysis/sizing.c src/analysis/sizing_stream.c src/analysis/sizing_life.c src/analysis/sizing_gear.c src/analysis/sizing_bolts.c src/analysis/loadcase.c
               src/analysis/collective.c src/analysis/pose.c src/analysis/state.c src/analysis/hydraulics.c
               src/analysis/raceway_pass.c src/analysis/raceway_flexible.c src/analysis/roller_pass.c src/analysis/run.c src/analysis/run_state.c
               DEPENDS slewlife_input slewlife_bearing slewlife_lubrication slewlife_fatigue slewlife_rainflow
                       slewlife_kernel slewlife_base m)
slewlife_stage(present SOURCES src/present/plot.c src/present/report.c src/present/report_sizing.c
               src/present/report_back.c src/present/report_collective.c src/present/report_hydraulics.c
               src/present/report_raceway.c src/present/report_roller.c
               src/present/results.c src/present/refcase.c src/present/run_outputs.c src/present/slewlife.c
               DEPENDS slewlife_analysis slewlife_input slewlife_bearing slewlife_lubrication slewlife_fatigue
                       slewlife_rainflow slewlife_kernel slewlife_base PkgConfig::CAIRO PkgConfig::PANGO m)
# design studies of a case (sweeps, tornado, Monte Carlo): many runs of the present stage
slewlife_stage(study SOURCES src/study/sweep.c src/study/sweep_report.c src/study/envelope.c src/study/envelope_report.c
               DEPENDS slewlife_present slewlife_analysis slewlife_input slewlife_bearing slewlife_kernel
                       slewlife_base PkgConfig::LIBXML2 PkgConfig::CAIRO PkgConfig::PANGO m)
# the whole library in one name (for tests, benches and users: slewlife::slewlife_core)
add_library(slewlife_core INTERFACE)
target_link_libraries(slewlife_core INTERFACE slewlife_study slewlife_present)

# the top of the pipeline: the command line
add_executable(slewlife src/cli/main.c src/cli/common.c src/cli/cli_rainflow.c src/cli/cli_sweep.c src/cli/cli_merge.c
               src/cli/cli_distribution.c src/cli/cli_envelope.c)
target_include_directories(slewlife PRIVATE ${CMAKE_SOURCE_DIR}/src/cli)
target_link_libraries(slewlife PRIVATE slewlife_core)

# installation: the program and its three man pages, the ten stage archives (libslewlife_base.a ..
# libslewlife_study.a, one a stage of src/) with the one public header slewlife.h (its opaque
# case and result) and the status.h it needs -- the stages' headers are internal, their
# structures free to change --, a pkg-config file and a CMake package (find_package(slewlife) ->
# slewlife::slewlife_core, which links all ten), and the documentation: README, the examples
# (the shipped cases, the case with cylinders, the tutorial's case) and the sample catalogue
# they name
set(public_headers ${CMAKE_SOURCE_DIR}/src/present/slewlife.h ${CMAKE_SOURCE_DIR}/src/base/status.h)
install(TARGETS slewlife RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS slewlife_core slewlife_study slewlife_present slewlife_analysis slewlife_input slewlife_fatigue slewlife_lubrication
                slewlife_bearing slewlife_rainflow slewlife_kernel slewlife_base EXPORT slewlifeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${public_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/slewlife)
install(FILES src/cli/slewlife.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES src/cli/slewlife-case.5 src/cli/slewlife-results.5 DESTINATION ${CMAKE_INSTALL_MANDIR}/man5)
install(FILES standards/catalogue-sample.xml standards/dutycycle.xsd DESTINATION ${CMAKE_INSTALL_DATADIR}/slewlife)
# the tutorial's case, taken from README.md's ```xml blocks (as the test readme_tutorial does)
find_program(SLEWLIFE_PYTHON3 python3 REQUIRED)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/my-excavator.xml
                   COMMAND ${SLEWLIFE_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/readme.py tutorial ${CMAKE_BINARY_DIR}/my-excavator.xml
                   DEPENDS ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/tests/readme.py
                   COMMENT "the tutorial's case my-excavator.xml from README.md")
add_custom_target(tutorial_case ALL DEPENDS ${CMAKE_BINARY_DIR}/my-excavator.xml)
install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES cases/excavator-working-cycle.xml cases/excavator-22t-maker.xml cases/excavator-40t-roller.xml cases/excavator-measured.xml
              cases/excavator-soft-sector.xml
              cases/excavator-measured.csv cases/salinic-digging.xml cases/salinic-digging-rest-to-rest.xml
              cases/excavator-working-cycle-soil.xml cases/salinic-digging-soil.xml
              tests/hydraulics-case.xml tests/fleet-case.xml ${CMAKE_BINARY_DIR}/my-excavator.xml
        DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
install(FILES standards/catalogue-sample.xml standards/catalogue-sample-roller.xml DESTINATION ${CMAKE_INSTALL_DOCDIR}/standards) # the examples' ../standards/
# the pkg-config file names the prefix it is installed under (cmake --install --prefix P, make
# install PREFIX=P), not the one configured: its prefix line is written at install time
set(SLEWLIFE_PC_PREFIX "@CMAKE_INSTALL_PREFIX@")
configure_file(src/slewlife.pc.in ${CMAKE_BINARY_DIR}/slewlife.pc.in @ONLY)
install(CODE "file(READ \"${CMAKE_BINARY_DIR}/slewlife.pc.in\" pc)
string(CONFIGURE \"\${pc}\" pc @ONLY)
file(WRITE \"${CMAKE_BINARY_DIR}/slewlife.pc\" \"\${pc}\")
file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig\" TYPE FILE
     FILES \"${CMAKE_BINARY_DIR}/slewlife.pc\")")
install(EXPORT slewlifeTargets NAMESPACE slewlife:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/slewlife)
include(CMakePackageConfigHelpers)
configure_package_config_file(src/slewlifeConfig.cmake.in ${CMAKE_BINARY_DIR}/slewlifeConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/slewlife)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/slewlifeConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/slewlifeConfig.cmake ${CMAKE_BINARY_DIR}/slewlifeConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/slewlife)

enable_testing()
foreach(t motion soil ringload collective dutycycle fatigue series plot bearing bolt sizing loadcase lubrication numfmt
          raceway numparse measured measured_child state hydraulics envelope raceway_pass raceway_bucket study study_cache roller roller_pass roller_case ring units api sink turning)
  add_executable(test_${t} tests/test_${t}.c)
  target_link_libraries(test_${t} PRIVATE slewlife_core)
  add_test(NAME ${t} COMMAND test_${t} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()
# the rainflow counter's test in five parts (test_rainflow PART: the examples and properties, the
# ring-downs of 2,049 to 5,000 reversals, of 100,000, of 10^6, the textbook comparison), so that
# ctest -j runs them side by side (test_rainflow alone runs them all)
add_executable(test_rainflow tests/test_rainflow.c)
target_link_libraries(test_rainflow PRIVATE slewlife_core)
foreach(part examples ringdown ringdown_100k ringdown_1m textbook)
  add_test(NAME rainflow_${part} COMMAND test_rainflow ${part} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(rainflow_${part} PROPERTIES LABELS unit)
endforeach()
# the same test on the counter's portable build alone (SL_RAINFLOW_PORTABLE_ONLY: no AVX path taken at run
# time), so that a machine with AVX still tests the path a machine without it takes: the examples and the
# textbook comparison (600 random trials against the simple counter)
add_executable(test_rainflow_portable tests/test_rainflow.c src/rainflow/rainflow.c)
target_compile_definitions(test_rainflow_portable PRIVATE SL_RAINFLOW_PORTABLE_ONLY)
target_link_libraries(test_rainflow_portable PRIVATE slewlife_core)
foreach(part examples textbook)
  add_test(NAME rainflow_portable_${part} COMMAND test_rainflow_portable ${part} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(rainflow_portable_${part} PROPERTIES LABELS unit)
endforeach()
add_test(NAME hydraulics_cli COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_hydraulics_cli.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(hydraulics_cli PROPERTIES LABELS cli)
add_test(NAME not_verified COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_not_verified.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(not_verified PROPERTIES LABELS cli)
# the HDF5 files of the measured-history tests, the reference case and the bench
add_executable(measured_h5gen tests/measured_h5gen.c)
target_link_libraries(measured_h5gen PRIVATE slewlife_core z) # zlib: the compressed chunk of --bomb
# allocation-failure injection: only slewlife's own calls to malloc, calloc and realloc are
# wrapped (the libraries' are not), and each is failed in turn over the whole run pipeline
add_executable(test_alloc tests/test_alloc.c)
target_link_libraries(test_alloc PRIVATE slewlife_core)
target_link_options(test_alloc PRIVATE -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc)
add_test(NAME alloc COMMAND test_alloc cases/salinic-digging.xml WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(alloc PROPERTIES LABELS alloc)
add_test(NAME cli COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_cli.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
if(SLEWLIFE_SANITIZE) # the installed archives are instrumented: so is the program built on them
  set(install_test_flags "-fsanitize=address,undefined")
endif()
add_test(NAME install COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_install.sh ${CMAKE_BINARY_DIR} "${install_test_flags}"
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# the outputs around hostile file systems, the cycle of 1200001 samples a test of its own (ctest -j)
add_test(NAME outputs COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_outputs.sh $<TARGET_FILE:slewlife> files
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME outputs_long COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_outputs.sh $<TARGET_FILE:slewlife> long
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME bad_input COMMAND sh ${CMAKE_SOURCE_DIR}/tests/bad-input/run.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME reference_cases COMMAND slewlife check WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME measured_case COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_measured_case.sh $<TARGET_FILE:slewlife>
         $<TARGET_FILE:measured_h5gen> WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME measured_hdf5 COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_measured_hdf5.sh $<TARGET_FILE:slewlife>
         $<TARGET_FILE:measured_h5gen> WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(measured_hdf5 PROPERTIES LABELS bad-input TIMEOUT 600)
add_test(NAME measured_nonrep COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_measured_nonrep.sh $<TARGET_FILE:slewlife>
         $<TARGET_FILE:measured_h5gen> WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# the shipped cases' runs that schema and report_text both read (tests/case_runs.sh)
add_test(NAME case_runs COMMAND sh ${CMAKE_SOURCE_DIR}/tests/case_runs.sh $<TARGET_FILE:slewlife> ${CMAKE_BINARY_DIR}/case-runs
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(case_runs PROPERTIES FIXTURES_SETUP case_runs)
add_test(NAME schema COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_schema.sh $<TARGET_FILE:slewlife> ${CMAKE_BINARY_DIR}/case-runs
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME report COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_report.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME report_text COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_report_text.sh $<TARGET_FILE:slewlife> ${CMAKE_BINARY_DIR}/case-runs
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME report_pages COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_report_pages.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
if(NOT SLEWLIFE_SANITIZE) # valgrind and ASan do not mix
  # memcheck: `check` of each reference case its own test (valgrind_CASE), and run, rainflow and a
  # refused case (valgrind_commands), so that ctest -j runs them side by side; the two whose size,
  # not their code paths, made them the longest (the soft sector's flexible rings, the measured
  # case's three cycles) `run` a shortened copy (test_valgrind.sh short: why it takes the same paths)
  file(GLOB valgrind_cases RELATIVE ${CMAKE_SOURCE_DIR}/cases CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cases/*.xml)
  set(valgrind_tests valgrind_commands)
  foreach(c ${valgrind_cases})
    string(REGEX REPLACE "\\.xml$" "" name ${c})
    set(how "")
    if(name STREQUAL "excavator-soft-sector" OR name STREQUAL "excavator-measured")
      set(how short)
    endif()
    add_test(NAME valgrind_${name} COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_valgrind.sh $<TARGET_FILE:slewlife>
             ${how} cases/${c} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    list(APPEND valgrind_tests valgrind_${name})
  endforeach()
  add_test(NAME valgrind_commands COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_valgrind.sh $<TARGET_FILE:slewlife>
           commands WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endif()
add_test(NAME readme_reference COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_readme.sh reference
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME readme_tutorial COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_readme.sh tutorial $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# the manual pages: slewlife-results(5) generated from the JSON Schema and the program's CSVs,
# slewlife(1) from slewlife.1.md and the commands' option tables (through --help), all three rendered
# without warnings (slewlife-case(5) is checked by readme_reference)
add_test(NAME docs_man COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_docs.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(docs_man PROPERTIES LABELS docs)
# every #include of src/<stage>/ within the stage's DEPENDS above (header-only upward use, which
# the layer check's link does not see); in every build, the sanitizer and fuzzing ones included
add_test(NAME layers COMMAND ${SLEWLIFE_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/test_layers.py ${CMAKE_SOURCE_DIR})
set_tests_properties(layers PROPERTIES LABELS docs)
# the schema's maxOccurs against their one home, the C constants (the loader's checks, the arrays)
add_test(NAME bounds COMMAND ${SLEWLIFE_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/test_bounds.py ${CMAKE_SOURCE_DIR})
set_tests_properties(bounds PROPERTIES LABELS docs)
add_test(NAME rainflow_vectors COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_rainflow_vectors.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(rainflow_vectors PROPERTIES LABELS unit)
add_test(NAME sweep COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_sweep.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(sweep PROPERTIES LABELS cli)
add_test(NAME soil_cli COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_soil.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(soil_cli PROPERTIES LABELS cli)
add_test(NAME distribution COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_distribution.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(distribution PROPERTIES LABELS cli)
# the distribution on flexible rings and their structures (issue 27, ring.h)
add_test(NAME distribution_flexible COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_flexible.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(distribution_flexible PROPERTIES LABELS cli)
# the bolts' fatigue on the flexible rings: the rigid limit and the soft sector (issue 27)
add_test(NAME boltfat COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_boltfat.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(boltfat PROPERTIES LABELS cli)
# the run's bolts on a condensed ring from its bolt block (issue 27), a matrix made by the test
add_test(NAME condensed_bolts COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_condensed_bolts.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(condensed_bolts PROPERTIES LABELS cli)
# the CalculiX route (gmsh and ccx: Debian's gmsh, calculix-ccx): skipped without them
add_test(NAME distribution_fe COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_fe.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(distribution_fe PROPERTIES LABELS cli SKIP_RETURN_CODE 77)
# the acceptance test: a full CalculiX model of a ring pair with its balls as nonlinear springs
add_test(NAME distribution_fe_full COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_fe_full.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(distribution_fe_full PROPERTIES LABELS cli SKIP_RETURN_CODE 77)
# the map/merge recipe in five independent parts (tests/test_merge.sh PART), so that ctest -j runs
# them side by side: the computed cycle (refusals, fleets, the 22 t case), the measured history
# (CSV, HDF5, forged states), the shipped cases with raceways, the roller case, the bucketed pass
foreach(part computed measured raceways roller bucketed)
  add_test(NAME merge_${part} COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_merge.sh $<TARGET_FILE:slewlife>
           $<TARGET_FILE:measured_h5gen> ${part}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(merge_${part} PROPERTIES LABELS cli SKIP_RETURN_CODE 77)
endforeach()
# a bucketed measured history that repeats itself bit for bit: its pieces merge to the one run
add_test(NAME pieces_known COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_pieces_known.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(pieces_known PROPERTIES LABELS cli)
add_test(NAME matrix COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_matrix.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(matrix PROPERTIES LABELS cli)
# its two flexible-ring structures (a condensed ring's bolt block, a radial bed): run, merge, sweep
add_test(NAME matrix_rings COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_matrix_rings.sh $<TARGET_FILE:slewlife>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(matrix_rings PROPERTIES LABELS cli)
# the test suite's own rules (issue 29): every test has a label (test_labels.sh, which reads
# ctest's listing of this folder), every line of tests/mutations.txt matches its file exactly once
add_test(NAME labels COMMAND sh ${CMAKE_SOURCE_DIR}/tests/test_labels.sh ${CMAKE_CTEST_COMMAND} ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME mutation_anchors COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/mutations.py check
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# labels, so that one kind can be run alone: ctest -L unit | cases | bad-input | report | cli |
# install | memcheck | docs | alloc (and fuzz, in the fuzzing build); the test labels fails when
# a test has none.  mutation_anchors is docs, not unit: under a mutation its FIND string is gone
set_tests_properties(motion soil ringload collective dutycycle fatigue series plot bearing bolt sizing loadcase
                     lubrication numfmt raceway numparse measured measured_child state hydraulics envelope raceway_pass raceway_bucket study study_cache roller roller_pass roller_case
                     ring units api sink turning
                     PROPERTIES LABELS unit)
set_tests_properties(reference_cases readme_tutorial measured_case measured_nonrep PROPERTIES LABELS cases)
set_tests_properties(bad_input outputs outputs_long PROPERTIES LABELS bad-input)
set_tests_properties(report report_text report_pages schema case_runs PROPERTIES LABELS report)
set_tests_properties(report_text schema PROPERTIES FIXTURES_REQUIRED case_runs)
set_tests_properties(cli PROPERTIES LABELS cli)
set_tests_properties(install PROPERTIES LABELS install)
set_tests_properties(readme_reference labels mutation_anchors PROPERTIES LABELS docs)
if(NOT SLEWLIFE_SANITIZE)
  set_tests_properties(${valgrind_tests} PROPERTIES LABELS memcheck)
endif()
# the slowest tests first: ctest -j starts the tests of the highest COST first, and a fresh build
# has no timings of its own yet (Testing/Temporary/CTestCostData.txt), so a long test started
# last would run alone at the end; only the order of the figures counts (rough seconds under ASan +
# UBSan): the fresh-clone CI at 89224db under ASan (raceway_bucket 89 s, bad_input 81, merge_bucketed
# 77, sweep 76, distribution_flexible 70, matrix 66, state 64, cli 57; matrix had 50 and started
# after a dozen shorter tests), less what h-tt3 measured off raceway_bucket, report_text and
# rainflow_ringdown_100k; case_runs, the fixture that report_text and schema wait for, before
# them; distribution_fe_full about 25 s since its bolts' element numbers
foreach(t_cost bad_input:190 merge_bucketed:185 sweep:180 distribution_flexible:175 raceway_bucket:170 matrix:165
               state:160 cli:150 case_runs:140 schema:130 pieces_known:120 merge_measured:115 report_text:110
               merge_computed:105 merge_roller:100 measured_hdf5:95 merge_raceways:90 rainflow_ringdown_100k:85
               matrix_rings:80 outputs:75 rainflow_ringdown_1m:50 outputs_long:40 distribution_fe_full:30
               numfmt:25 rainflow_textbook:20 rainflow_ringdown:15 series:12 sizing:10)
  string(REPLACE ":" ";" t_cost ${t_cost})
  list(GET t_cost 0 t)
  list(GET t_cost 1 cost)
  set_tests_properties(${t} PROPERTIES COST ${cost})
endforeach()
if(NOT SLEWLIFE_SANITIZE) # memcheck, in the release build the longest (the 40 t roller case's the most)
  set_tests_properties(${valgrind_tests} PROPERTIES COST 600)
endif()

if(SLEWLIFE_SANITIZE)
  get_property(all_tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${all_tests} PROPERTIES ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1;LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0;SLEWLIFE_TEST_PIECES=1 7;SLEWLIFE_TEST_MC=100;SLEWLIFE_TEST_SHORT=1")
  # (the merge, state and sweep tests' largest counts, and raceway_bucket's 10^5-sample comparison
  # (SLEWLIFE_TEST_SHORT: 2 x 10^4), only in the release build: under ASan the
  # same code runs at ten times the cost, and make test must stay within 15 minutes)
endif()

# benchmarks: built with the project, run on demand (make bench, from the release build); not in
# the sanitizer build, which make test would otherwise compile a second time for nothing
option(SLEWLIFE_BENCH "Build the benchmarks (tests/bench)" ON)
if(SLEWLIFE_SANITIZE OR SLEWLIFE_FUZZ)
  set(SLEWLIFE_BENCH OFF)
endif()
if(SLEWLIFE_BENCH) # (its body not indented)
foreach(b ringload rainflow report numfmt raceway csv sweep run measured)
  add_executable(bench_${b} tests/bench/bench_${b}.c)
  target_link_libraries(bench_${b} PRIVATE slewlife_core)
endforeach()
# the raceway load distribution along the working cycle (issue 13)
add_executable(bench_distribution tests/bench/bench_distribution.c)
target_link_libraries(bench_distribution PRIVATE slewlife_core)
# one flexible distribution on a 384-node condensed structure matrix (issue 27)
add_executable(bench_flexible tests/bench/bench_flexible.c)
target_link_libraries(bench_flexible PRIVATE slewlife_core)
# the ring-load kernel against Simbody (Debian's libsimbody-dev): C++ for this one bench
# only, built when a C++ compiler and Simbody's CMake package are found
include(CheckLanguage)
check_language(CXX)
if(CMAKE_CXX_COMPILER AND NOT SLEWLIFE_FUZZ)
  enable_language(CXX)
  find_package(Simbody CONFIG QUIET)
  if(Simbody_FOUND)
    add_executable(bench_simbody tests/bench/bench_simbody.cpp)
    target_include_directories(bench_simbody PRIVATE ${CMAKE_SOURCE_DIR}/tests/bench)
    target_link_libraries(bench_simbody PRIVATE slewlife_core ${Simbody_LIBRARIES})
  endif()
endif()

# the rainflow counter against a peer, a-ma72/rainflow: its minimal core compiled from the user's
# own clone (-DSLEWLIFE_RAINFLOW_PEER_DIR=/path/to/rainflow), never copied into this tree
set(SLEWLIFE_RAINFLOW_PEER_DIR "" CACHE PATH "a clone of a-ma72/rainflow, for bench_rainflow_peer")
if(SLEWLIFE_RAINFLOW_PEER_DIR)
  set(peer ${SLEWLIFE_RAINFLOW_PEER_DIR}/src/lib/minimal)
  add_executable(bench_rainflow_peer tests/bench/bench_rainflow_peer.c ${peer}/rainflow.c)
  target_compile_definitions(bench_rainflow_peer PRIVATE "PEER_RAINFLOW_H=\"${peer}/rainflow.h\"")
  target_link_libraries(bench_rainflow_peer PRIVATE slewlife_core m)
  set_source_files_properties(${peer}/rainflow.c PROPERTIES COMPILE_OPTIONS -w) # the peer's code as it is
endif()
endif() # SLEWLIFE_BENCH

if(SLEWLIFE_FUZZ)
  set(SLEWLIFE_FUZZ_SECONDS 60 CACHE STRING "seconds of each bounded fuzzing run (a number of inputs)")
  set(SLEWLIFE_FUZZ_SEED 1 CACHE STRING "libFuzzer's seed (0: a random one)")
  add_test(NAME fuzz COMMAND sh ${CMAKE_SOURCE_DIR}/tests/fuzz/run.sh ${CMAKE_BINARY_DIR} ${SLEWLIFE_FUZZ_SECONDS} ${SLEWLIFE_FUZZ_SEED}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(fuzz PROPERTIES LABELS fuzz TIMEOUT 1800)
  foreach(f dutycycle series run state hdf5)
    add_executable(fuzz_${f} tests/fuzz/fuzz_${f}.c)
    target_compile_options(fuzz_${f} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${f} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${f} PRIVATE slewlife_core)
  endforeach()
endif()
