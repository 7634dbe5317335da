# Common compile settings for every urbanray target: warnings, optional -Werror and sanitizers.
function(urbanray_target_settings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion -Wnon-virtual-dtor)
  # GCC 12 reports false -Wrestrict errors inside std::string's operator+ at -O3 (GCC bug
  # 105329); the warning is off until Debian's compiler has the fix.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(URBANRAY_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(URBANRAY_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# urbanray_module(NAME SOURCES... DEPS...): one library per module of docs/architecture.md, headers beside
# sources, included as "module/header.h" from src/.
function(urbanray_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(urbanray_${name} STATIC ${ARG_SOURCES})
  add_library(urbanray::${name} ALIAS urbanray_${name})
  target_include_directories(urbanray_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(urbanray_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  urbanray_target_settings(urbanray_${name})
endfunction()
