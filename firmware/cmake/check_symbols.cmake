# firmware/cmake/check_symbols.cmake: the symbol test of a firmware image, run by ctest:
#   cmake -DIMAGE=<elf> -DNM=<nm> -DOBJDUMP=<objdump> -DSIZE=<size> [-DEXPECTED=<check>,...] [-DSKIP=<check>,...]
#         -P check_symbols.cmake
# Each check lists the image's symbols of a kind that a firmware must not link, and FAILS if
# there are any, unless it is named in EXPECTED (a known finding, e.g. a later part of issue 9):
# then it says FINDING and lists them, and does not fail. SKIP names checks that do not apply
# (soft-double helpers, in an image that uses double on a core without a double FPU). It prints the image's sizes and its
# RAM use (.data + .bss) with the objects in it.
cmake_policy(VERSION 3.21)
foreach(v IMAGE NM OBJDUMP SIZE)
  if(NOT ${v})
    message(FATAL_ERROR "check_symbols.cmake: -D${v}=... is needed")
  endif()
endforeach()
get_filename_component(name "${IMAGE}" NAME)
string(REPLACE "," ";" EXPECTED "${EXPECTED}")
string(REPLACE "," ";" SKIP "${SKIP}")

execute_process(COMMAND ${NM} -S "${IMAGE}" OUTPUT_VARIABLE nm_out RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${NM} ${IMAGE} failed: ${status}")
endif()
# symbol names, defined or undefined (an image that links should have no undefined ones)
string(REGEX REPLACE "[^\n]* ([A-Za-z]) ([^\n]+)" "\\2" names "${nm_out}")
string(REPLACE "\n" ";" names "${names}")
list(REMOVE_DUPLICATES names)

# name;regex of each check
set(checks
  "heap|^(malloc|free|calloc|realloc|memalign|_malloc_r|_free_r|_calloc_r|_realloc_r|_sbrk|_sbrk_r|sbrk|__malloc_.*)$"
  "new/delete|^(_Znw.*|_Zna.*|_Zdl.*|_Zda.*)$"
  "__cxa_*|^__cxa_"
  "unwinding|^(_Unwind_.*|__aeabi_unwind_cpp_pr.*|__gxx_personality.*|__gnu_unwind_.*|__cxa_end_cleanup)$"
  "typeinfo or vtables|^(_ZTI.*|_ZTS.*|_ZTV.*)$"
  "errno|^(__errno|errno|_errno)$"
  "printf and stdio|^(printf|fprintf|sprintf|snprintf|vprintf|vfprintf|vsprintf|vsnprintf|iprintf|fiprintf|siprintf|_printf_.*|_vfprintf_r|_vfiprintf_r|_svfprintf_r|_svfiprintf_r|__sfvwrite_r|puts|fputs|fputc|putchar|fwrite|fflush|_fflush_r|stdout|stderr|_impure_ptr|__sinit)$"
  "abort and exit|^(abort|exit|_exit|atexit|__aeabi_atexit|_kill|_getpid|raise)$"
  "libm|^(sinf?|cosf?|tanf?|sqrtf?|asinf?|acosf?|atanf?|atan2f?|expf?|logf?|hypotf?|powf?|fmaf?|__ieee754_.*|__kernel_.*|__math_.*)$"
  "soft-double helpers|^(__aeabi_d.*|__aeabi_cd.*|__aeabi_[filu]+2d|__aeabi_f2d|__[a-z]+df[23]?|__[a-z]+dfsf2|__[a-z]+sfdf2|__float[a-z]*df|__fix[a-z]*df[a-z]*)$")
set(failed 0)
foreach(check IN LISTS checks)
  string(FIND "${check}" "|" bar)
  string(SUBSTRING "${check}" 0 ${bar} what)
  math(EXPR start "${bar} + 1")
  string(SUBSTRING "${check}" ${start} -1 regex)
  set(found "")
  foreach(n IN LISTS names)
    if(n MATCHES "${regex}")
      list(APPEND found "${n}")
    endif()
  endforeach()
  if(what IN_LIST SKIP)
    continue()
  endif()
  list(LENGTH found count)
  list(JOIN found " " found_text)
  if(count EQUAL 0)
    message("PASS     ${name}: no ${what}")
  elseif(what IN_LIST EXPECTED)
    message("FINDING  ${name}: ${count} ${what} (a known finding, not a failure): ${found_text}")
  else()
    message("FAIL     ${name}: ${count} ${what}: ${found_text}")
    set(failed 1)
  endif()
endforeach()

# Undefined symbols: none in a linked image (a weak reference left at 0 would be a hidden call)
string(REGEX MATCHALL "\n *[wU] [^\n]+" undefined "\n${nm_out}")
if(undefined)
  string(REPLACE "\n" " " undefined "${undefined}")
  message("FAIL     ${name}: undefined symbols:${undefined}")
  set(failed 1)
else()
  message("PASS     ${name}: no undefined or weak-undefined symbols")
endif()

# Unwind tables: .ARM.exidx absent or empty
execute_process(COMMAND ${OBJDUMP} -h "${IMAGE}" OUTPUT_VARIABLE headers)
if(headers MATCHES "\\.ARM\\.exidx +([0-9a-f]+)")
  math(EXPR exidx "0x${CMAKE_MATCH_1}")
else()
  set(exidx 0)
endif()
if(exidx EQUAL 0)
  message("PASS     ${name}: .ARM.exidx empty or absent")
else()
  message("FAIL     ${name}: .ARM.exidx holds ${exidx} bytes of unwind table")
  set(failed 1)
endif()

# Sizes and RAM
execute_process(COMMAND ${SIZE} -A "${IMAGE}" OUTPUT_VARIABLE sizes)
foreach(section isr_vector text data bss ARM.exidx)
  string(REPLACE "." "\\." s "${section}")
  if(sizes MATCHES "\n\\.${s} +([0-9]+)")
    set(${section} ${CMAKE_MATCH_1})
  else()
    set(${section} 0)
  endif()
endforeach()
math(EXPR flash "${isr_vector} + ${text} + ${data} + ${ARM.exidx}")
math(EXPR ram "${data} + ${bss}")
execute_process(COMMAND ${OBJDUMP} -t "${IMAGE}" OUTPUT_VARIABLE table)
string(REGEX MATCHALL "[^\n]* O \\.(data|bss)\t[0-9a-f]+ [^\n]+" objects "${table}")
set(object_text "")
foreach(o IN LISTS objects)
  string(REGEX REPLACE ".* O \\.(data|bss)\t0*([0-9a-f]+) (.*)" "\\3 (\\1, 0x\\2 B)" o "${o}")
  string(APPEND object_text " ${o}")
endforeach()
message("SIZE     ${name}: flash ${flash} bytes (vectors ${isr_vector}, .text+.rodata ${text}, .data ${data}); "
        "RAM ${ram} bytes (.data ${data} + .bss ${bss}), besides the stack:${object_text}")
if(failed)
  message(FATAL_ERROR "${name}: forbidden symbols or sections (above)")
endif()
