# lambert_set_warnings(target): the project's warning set; -Werror when LAMBERT_WERROR is ON.
function(lambert_set_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wno-missing-field-initializers  # Vk structs: `T info{sType}` zero-fills the rest
    -Wno-restrict  # GCC 12 false positive on std::string concatenation (GCC bug 105651)
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)  # -Wnull-dereference: false positives inside libstdc++ with GCC 12 at -O3
  if(LAMBERT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(LAMBERT_SANITIZE)
  add_compile_options(-fsanitize=${LAMBERT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${LAMBERT_SANITIZE})
endif()
