# boomrt_strict(target): the warning set for the project's own code.
# Third-party headers (Eigen, toml++, KDL, GoogleTest) come in as SYSTEM includes,
# so these flags only judge boomrt's sources.
function(boomrt_strict target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE
      -Wall -Wextra -Wpedantic -Wconversion -Wshadow
      -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wnull-dereference
      -Wformat=2 -Wimplicit-fallthrough)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
      # GCC 12 reports Eigen's SSE cross product of Vector3f (a 16-byte load of a
      # 12-byte object, masked by design) as out of bounds: a known false positive.
      target_compile_options(${target} PRIVATE -Wno-array-bounds)
    endif()
    if(BOOMRT_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()
