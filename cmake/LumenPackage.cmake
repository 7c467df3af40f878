# cpack -G DEB (in the build folder, after a build): two Debian packages from the install
# components of cmake/LumenInstall.cmake.
# - lumen: the commands, the presets and segment tables (share/lumen) and the desktop entry of the
#   main window (share/applications/lumen.desktop). Its shared-library dependencies (libvtk9.1,
#   libvtk9.1-qt, libqt5widgets5, libgdcm3.0, libopencv-*, ...) are found by dpkg-shlibdeps from
#   the binaries; xvfb is recommended (lumen-render starts a private Xvfb when DISPLAY is unset).
# - lumen-dev: the static libraries, include/lumen and lib/cmake/Lumen (find_package(Lumen)),
#   depending on lumen and on the development packages LumenConfig.cmake finds.
# The packages install under /usr (CPACK_PACKAGING_INSTALL_PREFIX); resources are found relative
# to the executables, so nothing depends on the build's CMAKE_INSTALL_PREFIX.
set(LUMEN_PACKAGE_CONTACT "Lumen maintainers" CACHE STRING
  "Maintainer field of the Debian packages (cpack -G DEB)")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME lumen)
set(CPACK_PACKAGE_VENDOR "Lumen")
set(CPACK_PACKAGE_CONTACT "${LUMEN_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_COMPONENTS_ALL Runtime Development)
# Each description's first line is its package's summary (CPACK_PACKAGE_DESCRIPTION_SUMMARY is left
# unset: CPack would put it above both).
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "Volume-visualization workstation for CT and MR
The lumen main window (a 3D view beside linked MPR views, transfer-function and segment
editing), lumen-render (headless rendering to PNG), lumen-info, lumen-convert and
lumen-segment, with the shipped presets and segment tables.")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION
  "Volume-visualization workstation for CT and MR (development files)
Lumen's modules as static libraries with their headers and the CMake package
(find_package(Lumen)): lumenRayCastMapper and lumenSliceMapper for any VTK program.")

set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME lumen)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "xvfb")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME lumen-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS "lumen (= ${PROJECT_VERSION}), libvtk9-dev (>= 9.1), \
libgdcm-dev, libopencv-dev, zlib1g-dev, libx11-dev, libgl-dev")
if(TARGET lumenWidgets)
  string(APPEND CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS ", libvtk9-qt-dev, qtbase5-dev")
endif()

include(CPack)
