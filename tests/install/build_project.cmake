# cmake -DSOURCE=DIR -DBINARY=DIR -DPREFIX=DIR -DGENERATOR=G -DCXX=PATH
#       [-DLAUNCHER=ccache] [-DFLAGS=...] [-DTARGET=T] [-DRUN=PROGRAM -DEXPECT=REGEX]
#       -P build_project.cmake
# Configures the CMake project SOURCE in a fresh BINARY against the installed
# PREFIX (CMAKE_PREFIX_PATH only: the source tree is not on any path), builds
# it (or only its target T), and runs BINARY/PROGRAM, which must exit 0 and
# print a line matching EXPECT.
file(REMOVE_RECURSE ${BINARY})
set(configure ${CMAKE_COMMAND} -S ${SOURCE} -B ${BINARY} -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX}
              -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(LAUNCHER)
  list(APPEND configure -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
if(FLAGS)
  list(APPEND configure -DCMAKE_CXX_FLAGS=${FLAGS} -DCMAKE_EXE_LINKER_FLAGS=${FLAGS})
endif()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

run("configuring ${SOURCE} against ${PREFIX}" ${configure})
set(build ${CMAKE_COMMAND} --build ${BINARY} --parallel 2)
if(TARGET)
  list(APPEND build --target ${TARGET})
endif()
run("building ${SOURCE} ${TARGET}" ${build})
if(RUN)
  run("${BINARY}/${RUN}" ${BINARY}/${RUN})
  message(STATUS "${output}")
  if(NOT output MATCHES "${EXPECT}")
    message(FATAL_ERROR "${RUN} printed no line matching \"${EXPECT}\"")
  endif()
endif()
