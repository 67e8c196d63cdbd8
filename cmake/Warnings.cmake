# lambert_set_warnings(target): the project's warning set; -Werror when LAMBERT_WERROR is ON.
function(lambert_set_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wno-missing-field-initializers  # Vk structs: `T info{sType}` zero-fills the rest
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>  # GCC 12 false positive on std::string concatenation (GCC bug 105651)
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)  # -Wnull-dereference: false positives inside libstdc++ with GCC 12 at -O3
  if(LAMBERT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # Sanitizer builds: every executable gets the runtime defaults and suppressions of
  # tests/sanitizers/ (see runtime_options.cpp there).
  get_target_property(type ${target} TYPE)
  if(LAMBERT_SANITIZE AND type STREQUAL "EXECUTABLE")
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/sanitizers/runtime_options.cpp)
    target_compile_definitions(${target} PRIVATE
      LAMBERT_SANITIZER_SUPPRESSIONS="${PROJECT_SOURCE_DIR}/tests/sanitizers")
  endif()
endfunction()

if(LAMBERT_SANITIZE)
  add_compile_options(-fsanitize=${LAMBERT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # GCC 12 with -fsanitize=address reports std::regex's own std::function members as "maybe
  # uninitialized" (GCC bug 105616, a false positive inside libstdc++); the normal build keeps
  # the warning.
  add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=${LAMBERT_SANITIZE})
endif()
