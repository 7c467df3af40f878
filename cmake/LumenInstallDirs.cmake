# The installed layout (GNUInstallDirs) and the build tree's copy of it.
#
# Lumen's executables find their shipped resources (presets, segment tables) relative to their own
# location: <bin>/LUMEN_RESOURCE_DIR_FROM_BIN/<kind>, i.e. <prefix>/share/lumen/presets from
# <prefix>/bin. No absolute path is compiled in, so an installed tree can move (cmake --install
# --prefix, the Debian package's /usr). The build tree mirrors that layout: build/share/lumen/<kind>
# are links to the source tree's resources/<kind>, so build/bin/* find the sources' files and an
# edited preset takes effect without a rebuild.
include(GNUInstallDirs)

set(LUMEN_INSTALL_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/lumen")
set(LUMEN_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/lumen")
set(LUMEN_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/Lumen")
set(LUMEN_RESOURCE_KINDS presets segments)

file(RELATIVE_PATH LUMEN_RESOURCE_DIR_FROM_BIN "${CMAKE_INSTALL_FULL_BINDIR}"
  "${CMAKE_INSTALL_FULL_DATADIR}/lumen")

function(lumen_link_build_resources)
  get_filename_component(dir "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${LUMEN_RESOURCE_DIR_FROM_BIN}"
    ABSOLUTE)
  file(MAKE_DIRECTORY "${dir}")
  foreach(kind IN LISTS LUMEN_RESOURCE_KINDS)
    set(link "${dir}/${kind}")
    set(source "${PROJECT_SOURCE_DIR}/resources/${kind}")
    if(IS_SYMLINK "${link}")
      file(READ_SYMLINK "${link}" current)
      if(NOT current STREQUAL source)
        file(REMOVE "${link}")
      endif()
    endif()
    if(NOT EXISTS "${link}")
      file(CREATE_LINK "${source}" "${link}" SYMBOLIC)
    endif()
  endforeach()
endfunction()
lumen_link_build_resources()
