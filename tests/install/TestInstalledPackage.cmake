# The installed package, as a user meets it (ctest InstalledPackage.RenderVolumeExample):
# 1. cmake --install the build into a fresh prefix under the build tree;
# 2. the layout: commands, shipped resources, headers, the CMake package files;
# 3. the installed lumen-render finds the installed resources by name (a preset present only in
#    the prefix, a shipped segment table), with LUMEN_PRESET_PATH unset;
# 4. examples/render-volume configured against the prefix (find_package(Lumen)), built, run,
#    and its PNG checked by lumenImageCheck (neither empty nor black).
#
# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DIMAGE_CHECK=... -DGENERATOR=...
#   -DCXX_COMPILER=... [-DCXX_LAUNCHER=...] [-DWITH_GUI=ON] -P TestInstalledPackage.cmake
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR IMAGE_CHECK GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "${var} is not set")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out
    ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "failed (${status}): ${command}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix "${WORK_DIR}/prefix")
set(example_build "${WORK_DIR}/render-volume-build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# 1. Install.
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")

# 2. The layout (GNUInstallDirs: bin, share, include, and lib or lib64 or lib/<arch>).
file(GLOB config "${prefix}/lib*/cmake/Lumen/LumenConfig.cmake"
  "${prefix}/lib/*/cmake/Lumen/LumenConfig.cmake")
set(expected bin/lumen-render bin/lumen-info bin/lumen-convert bin/lumen-segment
  share/lumen/presets/ct-angio.json share/lumen/segments/phantom-vessels.json
  include/lumen/lumenRayCastMapper.h include/lumen/lumenPhantom.h)
if(WITH_GUI)
  list(APPEND expected bin/lumen share/applications/lumen.desktop)
endif()
foreach(file IN LISTS expected)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()
if(NOT config)
  message(FATAL_ERROR "not installed: lib/cmake/Lumen/LumenConfig.cmake")
endif()
get_filename_component(config_dir "${config}" DIRECTORY)
if(NOT EXISTS "${config_dir}/LumenConfigVersion.cmake" OR
    NOT EXISTS "${config_dir}/LumenTargets.cmake")
  message(FATAL_ERROR "not installed: LumenConfigVersion.cmake or LumenTargets.cmake")
endif()

# 3. The installed command's resources: a preset that exists only in the prefix.
file(COPY_FILE "${prefix}/share/lumen/presets/ct-bone.json"
  "${prefix}/share/lumen/presets/installed-only.json")
run(${CMAKE_COMMAND} -E env --unset=LUMEN_PRESET_PATH
  "${prefix}/bin/lumen-render" --list-presets)
foreach(name ct-angio installed-only)
  if(NOT run_output MATCHES "${name}")
    message(FATAL_ERROR "installed lumen-render --list-presets lacks ${name}:\n${run_output}")
  endif()
endforeach()
run(${CMAKE_COMMAND} -E env --unset=LUMEN_PRESET_PATH
  "${prefix}/bin/lumen-render" --preset installed-only --segments phantom-vessels
  --size 64x64 --elevation -90 --zoom 1.3 --out "${WORK_DIR}/installed-lumen-render.png")
run("${IMAGE_CHECK}" "${WORK_DIR}/installed-lumen-render.png" 0.03 0.95)

# 4. The example, against the installed package only.
set(configure_args -S "${SOURCE_DIR}/examples/render-volume" -B "${example_build}"
  -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}"
  "-DLumen_DIR=${config_dir}"
  "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
if(CXX_LAUNCHER)
  list(APPEND configure_args "-DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER}")
endif()
run(${CMAKE_COMMAND} ${configure_args})
run(${CMAKE_COMMAND} --build "${example_build}")
run("${example_build}/render-volume" "${WORK_DIR}/render-volume.png")
run("${IMAGE_CHECK}" "${WORK_DIR}/render-volume.png" 0.05 0.95)
message(STATUS "${run_output}")
