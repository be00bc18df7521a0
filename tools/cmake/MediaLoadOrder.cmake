# Writes the shared libraries the media plug-in needs, each after every library it needs
# itself (a depth-first post-order of their DT_NEEDED entries), one soname per line.
#   cmake -DPLUGIN=fracaleido-media.so -DOUTPUT=list.txt -DOBJDUMP=objdump -P MediaLoadOrder.cmake
# media_library.cpp opens them in this order before the plug-in: each library's symbols are
# then looked up among its own dependencies, not along all ~260 of the plug-in's, and the
# loader's lock is held for one library at a time (docs/performance.md, "Start-up").
# Runs after each link of the plug-in; the list is embedded beside it (media_blob.cpp).
cmake_minimum_required(VERSION 3.20)
foreach(input PLUGIN OUTPUT OBJDUMP)
  if(NOT ${input})
    message(FATAL_ERROR "MediaLoadOrder.cmake: -D${input}=... is required")
  endif()
endforeach()

# Where this machine's loader finds each soname, from ldd (the loader's own search).
execute_process(COMMAND ldd ${PLUGIN} OUTPUT_VARIABLE resolved RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "MediaLoadOrder.cmake: ldd ${PLUGIN} failed (${status})")
endif()
string(REGEX MATCHALL "[^\n\t ]+ => /[^\n\t ]+" pairs "${resolved}")
foreach(pair IN LISTS pairs)
  string(REGEX REPLACE " => .*" "" soname "${pair}")
  string(REGEX REPLACE ".* => " "" path "${pair}")
  set(path_of_${soname} "${path}")
endforeach()

function(needed_by file result)
  execute_process(COMMAND ${OBJDUMP} -p ${file} OUTPUT_VARIABLE headers RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "MediaLoadOrder.cmake: ${OBJDUMP} -p ${file} failed (${status})")
  endif()
  string(REGEX MATCHALL "NEEDED +[^\n ]+" entries "${headers}")
  list(TRANSFORM entries REPLACE "NEEDED +" "")
  set(${result} "${entries}" PARENT_SCOPE)
endfunction()

# Depth-first without recursion limits: a stack of "soname:expanded" frames. A library is
# written when it is popped the second time, after everything it needs.
set(order "")
set(visited "")
needed_by(${PLUGIN} roots)
list(REVERSE roots)
set(stack "")
foreach(root IN LISTS roots)
  list(APPEND stack "${root}|0")
endforeach()
while(stack)
  list(POP_BACK stack frame)
  string(REPLACE "|" ";" frame "${frame}")
  list(GET frame 0 soname)
  list(GET frame 1 expanded)
  if(expanded)
    list(APPEND order ${soname})
    continue()
  endif()
  if(soname IN_LIST visited OR NOT DEFINED path_of_${soname})
    continue()  # seen already, or not found by ldd (the plug-in's own load will say so)
  endif()
  list(APPEND visited ${soname})
  list(APPEND stack "${soname}|1")
  needed_by(${path_of_${soname}} children)
  list(REVERSE children)
  foreach(child IN LISTS children)
    if(NOT child IN_LIST visited)
      list(APPEND stack "${child}|0")
    endif()
  endforeach()
endwhile()

list(JOIN order "\n" text)
file(WRITE ${OUTPUT}.tmp "${text}\n")
file(RENAME ${OUTPUT}.tmp ${OUTPUT})
