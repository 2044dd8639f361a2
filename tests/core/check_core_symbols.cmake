# Fails if the core archive references the heap, exceptions or RTTI.
# usage: cmake -DNM=<nm> -DARCHIVE=<libboomrt_core.a> -P check_core_symbols.cmake
execute_process(COMMAND ${NM} --undefined-only ${ARCHIVE}
                OUTPUT_VARIABLE undefined RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on ${ARCHIVE}: ${err}")
endif()
execute_process(COMMAND ${NM} ${ARCHIVE} OUTPUT_VARIABLE all_symbols)
string(LENGTH "${all_symbols}" total_len)
if(total_len LESS 100)
  message(FATAL_ERROR "${ARCHIVE} has no symbols: nothing was checked")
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
  message(FATAL_ERROR "core/ references forbidden symbols:\n${bad_text}")
endif()
message(STATUS "core archive ${ARCHIVE}: no heap, exception or RTTI symbols")
