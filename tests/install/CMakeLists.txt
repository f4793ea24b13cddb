# ctests of the installed package (docs/install.md): `cmake --install` into a fresh prefix under
# the build tree, then the installed binary, CMake package, pkg-config file, man pages and bash
# completion are used as a user would. check_install.sh holds the checks; the install.prefix
# test installs first (a fixture the others require).
set(prefix "${CMAKE_CURRENT_BINARY_DIR}/prefix")
set(check bash "${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh")
set(env "RODFLOW_BUILD=${PROJECT_BINARY_DIR}" "RODFLOW_PREFIX=${prefix}" "RODFLOW_SOURCE=${PROJECT_SOURCE_DIR}"
        "RODFLOW_WORK=${CMAKE_CURRENT_BINARY_DIR}/work" "CMAKE_COMMAND=${CMAKE_COMMAND}")
add_test(NAME install.prefix COMMAND ${check} prefix)
set_tests_properties(install.prefix PROPERTIES FIXTURES_SETUP rodflow_installed ENVIRONMENT "${env}" TIMEOUT 120)
foreach(check_name dry_run consumer pkgconfig man completion)
  add_test(NAME install.${check_name} COMMAND ${check} ${check_name})
  set_tests_properties(install.${check_name} PROPERTIES FIXTURES_REQUIRED rodflow_installed
                       ENVIRONMENT "${env}" TIMEOUT 300)
endforeach()
# The consumer builds compile against the installed headers: keep them out of each other's way.
set_tests_properties(install.consumer install.pkgconfig PROPERTIES RESOURCE_LOCK rodflow_consumer_build)
