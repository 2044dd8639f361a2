# Fails if one of core's archives references the heap, exceptions or RTTI.
# usage: cmake -DNM=<nm> -DARCHIVES=<libboomrt_core_dynamics.a,...> -P check_core_symbols.cmake
string(REPLACE "," ";" archives "${ARCHIVES}")
if(NOT archives)
  message(FATAL_ERROR "no archive given: nothing was checked")
endif()
set(forbidden
  "^ +U (malloc|calloc|realloc|free|aligned_alloc|posix_memalign)$"
  "^ +U _Znw"          # operator new
  "^ +U _Zna"          # operator new[]
  "^ +U _Zdl"          # operator delete
  "^ +U _Zda"          # operator delete[]
  "^ +U __cxa_throw$"
  "^ +U __cxa_allocate_exception$"
  "^ +U __cxa_begin_catch$"
  "^ +U __gxx_personality_v0$"
  "^ +U _ZTI"          # typeinfo (RTTI)
  "^ +U __dynamic_cast$")
foreach(archive ${archives})
  execute_process(COMMAND ${NM} --undefined-only ${archive}
                  OUTPUT_VARIABLE undefined RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm failed on ${archive}: ${err}")
  endif()
  execute_process(COMMAND ${NM} ${archive} OUTPUT_VARIABLE all_symbols)
  string(LENGTH "${all_symbols}" total_len)
  if(total_len LESS 100)
    message(FATAL_ERROR "${archive} has no symbols: nothing was checked")
  endif()
  string(REPLACE "\n" ";" lines "${undefined}")
  set(bad "")
  foreach(line ${lines})
    foreach(pattern ${forbidden})
      if(line MATCHES "${pattern}")
        list(APPEND bad "${line}")
      endif()
    endforeach()
  endforeach()
  if(bad)
    list(JOIN bad "\n" bad_text)
    message(FATAL_ERROR "${archive} references forbidden symbols:\n${bad_text}")
  endif()
  message(STATUS "core archive ${archive}: no heap, exception or RTTI symbols")
endforeach()
