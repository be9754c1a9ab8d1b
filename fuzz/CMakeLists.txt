# Fuzz targets, one per input format (FLEET_FUZZ=ON). Under clang with libFuzzer each target is a libFuzzer
# binary (-fsanitize=fuzzer); otherwise it links the seeded mutation driver (MutationDriver.cpp), which takes
# the same `-runs=N -seed=S CORPUS...` arguments. scripts/fuzz.sh runs them all on seeds from data/.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
check_cxx_source_compiles("
    #include <cstddef>
    #include <cstdint>
    extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t *, std::size_t) { return 0; }" FLEET_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)

add_library(fleet_fuzz_support STATIC FuzzInput.cpp)
target_link_libraries(fleet_fuzz_support PUBLIC core)
if(FLEET_HAVE_LIBFUZZER)
    message(STATUS "fuzz targets: libFuzzer")
else()
    message(STATUS "fuzz targets: seeded mutation driver (no libFuzzer with this compiler)")
    target_sources(fleet_fuzz_support PRIVATE MutationDriver.cpp)
endif()

add_custom_target(fuzz_targets)
# fleet_fuzz_target(NAME LIBRARY): fuzz_NAME from NAMEFuzz.cpp, linked to LIBRARY.
function(fleet_fuzz_target name library)
    add_executable(fuzz_${name} ${name}Fuzz.cpp)
    target_link_libraries(fuzz_${name} PRIVATE fleet_fuzz_support ${library})
    if(FLEET_HAVE_LIBFUZZER)
        target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
        target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    endif()
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
    add_dependencies(fuzz_targets fuzz_${name})
endfunction()

fleet_fuzz_target(Scenario estimation)
fleet_fuzz_target(MovingAiMap core)
fleet_fuzz_target(MovingAiScen core)
fleet_fuzz_target(RosMap core)
fleet_fuzz_target(Pgm core)
fleet_fuzz_target(QTable allocation)
fleet_fuzz_target(AllocationInstance allocation)
fleet_fuzz_target(BenchmarkLog bench)
