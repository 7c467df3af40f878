# LUMEN_CPU_ARCH: the instruction set the rendering core (modules/Rendering) is compiled for.
#   auto  (default) x86-64-v3 (AVX2, FMA, SSE4.1) when the compiler takes -march=x86-64-v3 and
#         the machine that configures runs it; otherwise the compiler's default
#   none  the compiler's default (portable binaries)
#   other any -march value, e.g. native
# The core's sample loops are floating-point bound; v3 gives the compiler FMA, rounding
# instructions for floor/ceil and wider vectors. Only the Rendering module is affected.
include(CheckCXXCompilerFlag)

set(LUMEN_CPU_ARCH "auto" CACHE STRING "instruction set of the rendering core: auto, none or a -march value")

function(lumen_cpu_flags out)
  set(flags "")
  if(LUMEN_CPU_ARCH STREQUAL "auto")
    if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT CMAKE_CROSSCOMPILING)
      check_cxx_compiler_flag(-march=x86-64-v3 LUMEN_HAVE_MARCH_V3)
      if(LUMEN_HAVE_MARCH_V3)
        if(NOT DEFINED LUMEN_CPU_RUNS_V3)
          set(probe "${CMAKE_BINARY_DIR}/CMakeFiles/lumen_cpu_probe.cxx")
          file(WRITE "${probe}" "int main() { __builtin_cpu_init(); return (__builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") && __builtin_cpu_supports(\"sse4.1\") && __builtin_cpu_supports(\"bmi2\")) ? 0 : 1; }\n")
          try_run(run_result compile_result "${CMAKE_BINARY_DIR}/lumen_cpu_probe" "${probe}")
          if(compile_result AND run_result EQUAL 0)
            set(LUMEN_CPU_RUNS_V3 ON CACHE INTERNAL "this machine runs x86-64-v3 code")
          else()
            set(LUMEN_CPU_RUNS_V3 OFF CACHE INTERNAL "this machine runs x86-64-v3 code")
          endif()
        endif()
        if(LUMEN_CPU_RUNS_V3)
          set(flags -march=x86-64-v3)
        endif()
      endif()
    endif()
  elseif(NOT LUMEN_CPU_ARCH STREQUAL "none" AND NOT LUMEN_CPU_ARCH STREQUAL "")
    set(flags -march=${LUMEN_CPU_ARCH})
  endif()
  if(flags)
    message(STATUS "Lumen: rendering core compiled with ${flags}")
  else()
    message(STATUS "Lumen: rendering core compiled for the compiler's default instruction set")
  endif()
  set(${out} "${flags}" PARENT_SCOPE)
endfunction()
