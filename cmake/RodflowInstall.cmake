# Install rules of the package (docs/install.md): the rodflow binary, the exported CMake package
# (find_package(rodflow) -> rodflow::core), rodflow.pc, the shipped datasets under
# share/rodflow/datasets, man pages generated from the --help texts by help2man, and the bash
# completion generated from the same texts. Module libraries and headers are installed by
# src/CMakeLists.txt and minimal_dem/CMakeLists.txt into the same export set.
include(CMakePackageConfigHelpers)
set(RODFLOW_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/rodflow")

install(TARGETS rodflow RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY datasets DESTINATION ${CMAKE_INSTALL_DATADIR}/rodflow)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")

# The module libraries (src/CMakeLists.txt registers each), and whether one links OpenSSL.
get_property(rodflow_modules GLOBAL PROPERTY RODFLOW_MODULES)
set(RODFLOW_USES_OPENSSL OFF)
foreach(module IN LISTS rodflow_modules)
  get_target_property(module_links ${module} INTERFACE_LINK_LIBRARIES)
  if(module_links MATCHES "OpenSSL::")
    set(RODFLOW_USES_OPENSSL ON)
  endif()
endforeach()

# --- CMake package
if(RODFLOW_USES_OPENSSL)
  set(RODFLOW_FIND_OPENSSL "find_dependency(OpenSSL COMPONENTS Crypto)")
endif()
install(EXPORT rodflowTargets NAMESPACE rodflow:: DESTINATION ${RODFLOW_CMAKE_DIR})
configure_package_config_file(cmake/rodflowConfig.cmake.in "${PROJECT_BINARY_DIR}/rodflowConfig.cmake"
                              INSTALL_DESTINATION ${RODFLOW_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/rodflowConfigVersion.cmake" COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/rodflowConfig.cmake" "${PROJECT_BINARY_DIR}/rodflowConfigVersion.cmake"
        DESTINATION ${RODFLOW_CMAKE_DIR})

# --- pkg-config: the module libraries in one link group (static, they refer to each other), then
# what they link. Ceres and OpenMP have no .pc file on Debian: named directly.
set(RODFLOW_PC_LIBS "")
foreach(module IN LISTS rodflow_modules ITEMS minimal_dem)
  get_target_property(module_type ${module} TYPE)
  if(module_type STREQUAL "STATIC_LIBRARY")
    string(APPEND RODFLOW_PC_LIBS " -l${module}")
  endif()
endforeach()
set(RODFLOW_PC_REQUIRES "hdf5 gsl eigen3 zlib nlohmann_json tomlplusplus")
if(RODFLOW_USES_OPENSSL)
  string(APPEND RODFLOW_PC_REQUIRES " libcrypto")
endif()
# prefix relative to the .pc file: `cmake --install --prefix P` may choose P after configuring.
file(RELATIVE_PATH RODFLOW_PC_UP "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(cmake/rodflow.pc.in "${PROJECT_BINARY_DIR}/rodflow.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/rodflow.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# --- man pages and bash completion, regenerated whenever the binary changes
set(RODFLOW_MAN_DIR "${PROJECT_BINARY_DIR}/man/man1")
set(RODFLOW_COMPLETION "${PROJECT_BINARY_DIR}/completion/rodflow")
find_program(HELP2MAN help2man)
if(HELP2MAN)
  add_custom_command(OUTPUT "${RODFLOW_MAN_DIR}/rodflow.1"
                     COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/gen-man-pages.sh" $<TARGET_FILE:rodflow>
                             "${RODFLOW_MAN_DIR}" "${PROJECT_VERSION}"
                     DEPENDS rodflow "${PROJECT_SOURCE_DIR}/scripts/gen-man-pages.sh"
                             "${PROJECT_SOURCE_DIR}/scripts/cli-tree.sh"
                     COMMENT "Generating man pages from the --help texts (help2man)" VERBATIM)
  add_custom_target(rodflow_man ALL DEPENDS "${RODFLOW_MAN_DIR}/rodflow.1")
  install(DIRECTORY "${RODFLOW_MAN_DIR}/" DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 FILES_MATCHING PATTERN "*.1")
else()
  message(WARNING "help2man not found (Debian package help2man): no man pages will be installed")
endif()
add_custom_command(OUTPUT "${RODFLOW_COMPLETION}"
                   COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/gen-bash-completion.sh" $<TARGET_FILE:rodflow>
                           "${RODFLOW_COMPLETION}"
                   DEPENDS rodflow "${PROJECT_SOURCE_DIR}/scripts/gen-bash-completion.sh"
                           "${PROJECT_SOURCE_DIR}/scripts/cli-tree.sh"
                   COMMENT "Generating the bash completion from the --help texts" VERBATIM)
add_custom_target(rodflow_completion ALL DEPENDS "${RODFLOW_COMPLETION}")
install(FILES "${RODFLOW_COMPLETION}" DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
