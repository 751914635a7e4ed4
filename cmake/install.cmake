# What `cmake --install build --prefix P` puts under P, and the Debian package `cpack -G DEB`
# makes of it: the executable, the Python module with the run readers and figure scripts, the
# two script commands, the examples and the documents.
include(GNUInstallDirs)

install(TARGETS creepdem_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Debian's python3 reads /usr/lib/python3.X/dist-packages and /usr/local/lib/python3.X/dist-packages,
# so one relative folder serves both prefixes.
if(CREEPDEM_BUILD_PYTHON)
  set(CREEPDEM_PYTHON_INSTALL_DIR
      "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
      CACHE STRING "Where the Python module and scripts go, relative to the prefix")
  install(TARGETS creepdem_python LIBRARY DESTINATION ${CREEPDEM_PYTHON_INSTALL_DIR})
  install(FILES python/creepdem_results.py python/plot_kwok2010.py DESTINATION ${CREEPDEM_PYTHON_INSTALL_DIR})
  install(FILES python/report.py DESTINATION ${CREEPDEM_PYTHON_INSTALL_DIR} RENAME creepdem_report.py)
  install(PROGRAMS packaging/creepdem-report packaging/creepdem-plot DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md CHANGELOG.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} RENAME copyright)

set(CPACK_PACKAGE_NAME creepdem)
set(CPACK_PACKAGE_VENDOR "creepdem developers")
set(CPACK_PACKAGE_CONTACT "creepdem developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "DEM engine for thermally activated creep in granular soils (MIT licence)")
set(CPACK_PACKAGE_DESCRIPTION
    "Discrete element simulation of granular soils whose contacts slide by rate-process friction, after Kwok and Bolton (2010): sample generation, isotropic and drained triaxial compression, creep from milliseconds to years, sweeps, checkpoints, ParaView snapshots, HTML reports and a Python module. Licence: MIT.")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGE_FILE_NAME "creepdem_${PROJECT_VERSION}_amd64")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # libraries from the linked ones (dpkg-shlibdeps)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-numpy, python3-matplotlib")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "openmpi-bin")  # mpirun, for sweeps over processes
include(CPack)
