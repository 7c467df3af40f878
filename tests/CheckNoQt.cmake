# Checks that an executable does not depend on Qt (or on VTK's Qt modules), as a ctest test:
#   cmake -DBINARY=<file> -DLINK_COMMAND=<file> [-DNINJA_OUTPUT=<path>] [-DEXPECT_QT=ON]
#         -P CheckNoQt.cmake
# Two views of the dependency, both of which must be free of Qt:
# - the ELF NEEDED entries of BINARY (readelf -d): what the loader will map;
# - the command that linked it: LINK_COMMAND is the Makefile generators' link.txt, or, with
#   NINJA_OUTPUT set, build.ninja, searched for the link step of NINJA_OUTPUT. Debian's GCC links
#   with --as-needed, which drops unused libraries from NEEDED, so only the link command shows a
#   Qt library that is linked but unused (what every executable carried when all linked
#   ${VTK_LIBRARIES}).
# EXPECT_QT=ON inverts the check, for an executable that must link Qt (the main window): it
# shows that the check finds Qt where it is.
set(qt_pattern "(^|[/ ;:])(lib)?(Qt[56][A-Za-z]*|vtkGUISupportQt[^ ]*|vtkRenderingQt[^ ]*|vtkViewsQt[^ ]*)")

if(NOT EXISTS "${BINARY}")
  message(FATAL_ERROR "${BINARY}: not built")
endif()
find_program(READELF readelf REQUIRED)
execute_process(COMMAND ${READELF} -d "${BINARY}" OUTPUT_VARIABLE dynamic RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "readelf -d ${BINARY} failed (${rc})")
endif()
string(REGEX MATCHALL "Shared library: \\[[^]]*\\]" needed "${dynamic}")
if(NOT needed)
  message(FATAL_ERROR "${BINARY}: no NEEDED entries found")
endif()
set(needed_qt "")
foreach(entry IN LISTS needed)
  string(REGEX REPLACE "Shared library: \\[(.*)\\]" "\\1" library "${entry}")
  if(library MATCHES "${qt_pattern}")
    list(APPEND needed_qt "${library}")
  endif()
endforeach()

if(NINJA_OUTPUT)
  file(STRINGS "${LINK_COMMAND}" lines)
  set(command "")
  set(in_step FALSE)
  foreach(line IN LISTS lines)
    if(line MATCHES "^build ")
      set(in_step FALSE)
      if(line MATCHES "^build ${NINJA_OUTPUT}: CXX_EXECUTABLE_LINKER")
        set(in_step TRUE)
        string(APPEND command "${line}\n")
      endif()
    elseif(in_step)
      string(APPEND command "${line}\n")
    endif()
  endforeach()
else()
  file(READ "${LINK_COMMAND}" command)
endif()
if(NOT command MATCHES "[^ \n]")
  message(FATAL_ERROR "no link command for ${BINARY} in ${LINK_COMMAND}")
endif()
string(REGEX REPLACE "[ \t\n]+" ";" words "${command}")
set(linked_qt "")
foreach(word IN LISTS words)
  get_filename_component(name "${word}" NAME)
  if(name MATCHES "${qt_pattern}" OR word MATCHES "^Qt[56]::")
    list(APPEND linked_qt "${name}")
  endif()
endforeach()

if(EXPECT_QT)
  if(NOT linked_qt OR NOT needed_qt)
    message(FATAL_ERROR "${BINARY}: expected Qt on its link line and in NEEDED; "
      "link line: '${linked_qt}', NEEDED: '${needed_qt}'")
  endif()
  message(STATUS "${BINARY} links Qt, as it must: ${needed_qt}")
else()
  if(linked_qt OR needed_qt)
    message(FATAL_ERROR "${BINARY} depends on Qt: link line: '${linked_qt}', NEEDED: '${needed_qt}'")
  endif()
  list(LENGTH needed count)
  message(STATUS "${BINARY}: no Qt on its link line or among its ${count} NEEDED libraries")
endif()
