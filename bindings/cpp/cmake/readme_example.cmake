# trifocal_cpp_readme_example(OUT): writes the ```cpp block of
# bindings/cpp/README.md to OUT, so that the example the README shows is
# the one that is compiled and run (tests and examples/installed).
set(TRIFOCAL_CPP_README "${CMAKE_CURRENT_LIST_DIR}/../README.md")

function(trifocal_cpp_readme_example out)
  set(readme "${TRIFOCAL_CPP_README}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${readme}")
  file(READ "${readme}" text)
  set(fence "```cpp\n")
  string(FIND "${text}" "${fence}" begin)
  if(begin EQUAL -1)
    message(FATAL_ERROR "${readme}: no ```cpp block")
  endif()
  string(LENGTH "${fence}" skip)
  math(EXPR begin "${begin} + ${skip}")
  string(SUBSTRING "${text}" ${begin} -1 text)
  string(FIND "${text}" "\n```" end)
  if(end EQUAL -1)
    message(FATAL_ERROR "${readme}: the ```cpp block does not end")
  endif()
  math(EXPR end "${end} + 1")
  string(SUBSTRING "${text}" 0 ${end} text)
  # through a copy that changes only with the text: no rebuild otherwise
  file(WRITE "${out}.new" "${text}")
  configure_file("${out}.new" "${out}" COPYONLY)
endfunction()
