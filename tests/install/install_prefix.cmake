# cmake -DBUILD=DIR -DPREFIX=DIR -P install_prefix.cmake: installs the
# development component of the build DIR into a fresh PREFIX.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX} --component development
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD} --prefix ${PREFIX} failed (${status})")
endif()
if(NOT EXISTS ${PREFIX}/lib/cmake/mrdfs/mrdfsConfig.cmake OR NOT EXISTS ${PREFIX}/lib/cmake/mrdfs/mrdfsConfigVersion.cmake)
  message(FATAL_ERROR "${PREFIX}/lib/cmake/mrdfs: no mrdfsConfig.cmake and mrdfsConfigVersion.cmake installed")
endif()
