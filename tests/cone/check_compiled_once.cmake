# The double description method is compiled once (src/cone/double_description.cpp, its
# explicit instantiations; the header declares them extern): no other object of the library
# may define a symbol of DoubleDescription<...>, and that one must (so that a renamed class or
# a failing nm cannot pass this test silently).
#
#   cmake -DNM=nm -DOBJECTS="a.o;b.o" -P check_compiled_once.cmake
cmake_policy(SET CMP0057 NEW)
set(found_in_dd 0)
set(faults "")
foreach(object IN LISTS OBJECTS)
  execute_process(COMMAND ${NM} -C --defined-only ${object} OUTPUT_VARIABLE symbols
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NM} failed on ${object}")
  endif()
  string(REGEX MATCHALL "[^\n]*polycone::detail::DoubleDescription<[^\n]*" defined "${symbols}")
  list(LENGTH defined count)
  get_filename_component(name ${object} NAME)
  if(name STREQUAL "double_description.cpp.o" OR name STREQUAL "double_description.cpp.obj")
    set(found_in_dd ${count})
  elseif(count GREATER 0)
    list(GET defined 0 first)
    string(APPEND faults "\n  ${name}: ${count} symbols of DoubleDescription, e.g. ${first}")
  endif()
endforeach()
if(faults)
  message(FATAL_ERROR "the double description is compiled outside double_description.cpp:${faults}")
endif()
if(found_in_dd EQUAL 0)
  message(FATAL_ERROR "double_description.cpp's object defines no DoubleDescription symbol")
endif()
message(STATUS "DoubleDescription: ${found_in_dd} symbols, all in double_description.cpp")
