# mps_add_variant(): one variant folder as an object library, its ISA flags and isolation test.
#
# mps_add_variant([ISA avx512|highway] [BASELINE file...] [SOURCES file...] [LINK target...])
# Called from variants/FOLDER/CMakeLists.txt. Builds every .cpp of the folder (a glob: a new
# kernel file needs no edit here) into the object library mps_variant_FOLDER. With an ISA, the
# folder's kernel translation units carry its flags, and variant.cpp, state.cpp and the
# BASELINE files stay baseline x86-64 code:
#   avx512:  -mavx512f (the only subset used) and no FMA contraction, so lanes round as the
#            scalar code does; ctest's isa_isolation_mps_variant_FOLDER holds the kernel
#            objects to defining no weak code at all.
#   highway: no FMA contraction (the target attributes are Highway's own, per function, from
#            foreach_target.h), AVX3_DL opted in; the isolation test holds every object to
#            defining no weak function with AVX (or SVE) instructions.
# SOURCES adds baseline files from outside the folder; LINK replaces the default
# mps_core OpenMP::OpenMP_CXX.
function(mps_add_variant)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "ISA" "BASELINE;SOURCES;LINK")
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "mps_add_variant(${folder}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  set(dir ${CMAKE_CURRENT_SOURCE_DIR})
  file(GLOB sources CONFIGURE_DEPENDS RELATIVE ${dir} ${dir}/*.cpp)
  set(baseline variant.cpp state.cpp ${arg_BASELINE})
  foreach(file ${arg_BASELINE})
    if(NOT file IN_LIST sources)
      message(FATAL_ERROR "mps_add_variant(${folder}): BASELINE ${file} is not in the folder")
    endif()
  endforeach()
  set(kernels ${sources})
  list(REMOVE_ITEM kernels ${baseline})
  list(TRANSFORM sources PREPEND ${dir}/)
  list(TRANSFORM kernels PREPEND ${dir}/)

  set(target mps_variant_${folder})
  add_library(${target} OBJECT ${sources} ${arg_SOURCES})
  if(NOT arg_LINK)
    set(arg_LINK mps_core OpenMP::OpenMP_CXX)
  endif()
  target_link_libraries(${target} PUBLIC ${arg_LINK})

  if(NOT arg_ISA)
    return()
  endif()
  set(check ${CMAKE_SOURCE_DIR}/tests/check_isa_isolation.sh)
  if(arg_ISA STREQUAL "avx512")
    # (gcc 12 warns "may be used uninitialized" inside its own _mm512_reduce_* intrinsics: a
    # false positive, silenced here only.)
    set_source_files_properties(
      ${kernels} PROPERTIES COMPILE_OPTIONS "-mavx512f;-ffp-contract=off;-Wno-maybe-uninitialized")
    # The baseline objects are left out by name: only kernel objects must be free of weak code.
    list(TRANSFORM baseline REPLACE "[.]" "[.]")
    list(JOIN baseline "|" baseline_pattern)
    set(kernel_objects "$<FILTER:$<TARGET_OBJECTS:${target}>,EXCLUDE,/(${baseline_pattern})[.]o$>")
    add_test(NAME isa_isolation_${target} COMMAND ${check} ${kernel_objects} COMMAND_EXPAND_LISTS)
  elseif(arg_ISA STREQUAL "highway")
    set_source_files_properties(${kernels} PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
    target_compile_definitions(${target} PUBLIC HWY_WANT_AVX3_DL)
    target_link_libraries(${target} PUBLIC PkgConfig::HWY)
    add_test(NAME isa_isolation_${target}
             COMMAND ${check} --dispatched $<TARGET_OBJECTS:${target}> COMMAND_EXPAND_LISTS)
    if(CMAKE_CROSSCOMPILING)  # the objects' own binutils (aarch64-linux-gnu-objdump, ...)
      set_tests_properties(isa_isolation_${target} PROPERTIES
                           ENVIRONMENT "NM=${CMAKE_NM};OBJDUMP=${CMAKE_OBJDUMP}")
    endif()
  else()
    message(FATAL_ERROR "mps_add_variant(${folder}): ISA must be avx512 or highway, not ${arg_ISA}")
  endif()
endfunction()
