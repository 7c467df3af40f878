# cmake --install: the commands, the shipped resources, the module libraries with their headers,
# the desktop entry and the Lumen CMake package (find_package(Lumen) gives Lumen::Core, Lumen::IO,
# ..., Lumen::Rendering; LumenConfig.cmake.in finds their dependencies).
#
# Components: Runtime (commands, resources, desktop entry) and Development (libraries, headers,
# the package files); cmake/LumenPackage.cmake makes one Debian package of each.
include(CMakePackageConfigHelpers)

function(lumen_install_project)
  # The commands users run. The benchmarks are not installed: they need the test data and, for
  # lumen-dicom-bench, the tests' synthetic-DICOM writer.
  set(lumen_commands lumen-render lumen-info lumen-convert lumen-segment)
  if(TARGET lumen)
    list(APPEND lumen_commands lumen)
  endif()
  install(TARGETS ${lumen_commands} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)

  foreach(kind IN LISTS LUMEN_RESOURCE_KINDS)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/${kind}/
      DESTINATION ${LUMEN_INSTALL_DATADIR}/${kind} COMPONENT Runtime
      FILES_MATCHING PATTERN "*.json")
  endforeach()
  if(TARGET lumen)
    install(FILES ${PROJECT_SOURCE_DIR}/resources/lumen.desktop
      DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT Runtime)
  endif()

  # The modules: static libraries exported as Lumen::<Name>, their headers in include/lumen.
  # Headers that include a private dependency's headers are not installed (GDCM stays private).
  set(lumen_private_headers lumenDICOMTags.h)
  get_property(lumen_modules GLOBAL PROPERTY LUMEN_MODULES)
  set(lumen_module_targets "")
  foreach(name IN LISTS lumen_modules)
    set(target lumen${name})
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
    # Lumen's headers are C++17; users of the package get it too.
    set_property(TARGET ${target} APPEND PROPERTY INTERFACE_COMPILE_FEATURES cxx_std_17)
    list(APPEND lumen_module_targets ${target})
    get_target_property(dir ${target} SOURCE_DIR)
    file(GLOB headers CONFIGURE_DEPENDS "${dir}/*.h")
    foreach(header IN LISTS lumen_private_headers)
      list(FILTER headers EXCLUDE REGEX "/${header}$")
    endforeach()
    install(FILES ${headers} DESTINATION ${LUMEN_INSTALL_INCLUDEDIR} COMPONENT Development)
  endforeach()
  install(TARGETS ${lumen_module_targets} EXPORT LumenTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
    INCLUDES DESTINATION ${LUMEN_INSTALL_INCLUDEDIR})
  install(EXPORT LumenTargets NAMESPACE Lumen:: DESTINATION ${LUMEN_INSTALL_CMAKEDIR}
    COMPONENT Development)

  # The VTK components the package config asks for: every VTK module a Lumen module links, publicly
  # or privately (static libraries carry their private link dependencies).
  set(LUMEN_PACKAGE_VTK_COMPONENTS "")
  foreach(target IN LISTS lumen_module_targets)
    get_target_property(links ${target} LINK_LIBRARIES)
    foreach(link IN LISTS links)
      if(link MATCHES "^VTK::(.+)$")
        list(APPEND LUMEN_PACKAGE_VTK_COMPONENTS ${CMAKE_MATCH_1})
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES LUMEN_PACKAGE_VTK_COMPONENTS)
  list(SORT LUMEN_PACKAGE_VTK_COMPONENTS)
  set(LUMEN_PACKAGE_HAS_WIDGETS OFF)
  if(TARGET lumenWidgets)
    set(LUMEN_PACKAGE_HAS_WIDGETS ON)
  endif()

  configure_package_config_file(cmake/LumenConfig.cmake.in
    "${PROJECT_BINARY_DIR}/LumenConfig.cmake" INSTALL_DESTINATION ${LUMEN_INSTALL_CMAKEDIR})
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/LumenConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion)
  install(FILES "${PROJECT_BINARY_DIR}/LumenConfig.cmake"
    "${PROJECT_BINARY_DIR}/LumenConfigVersion.cmake"
    DESTINATION ${LUMEN_INSTALL_CMAKEDIR} COMPONENT Development)
endfunction()
lumen_install_project()
