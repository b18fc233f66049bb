# `brash` installed, and packaged as a Debian package: `cpack -G DEB` in the build folder makes
# brash_<version>_amd64.deb. Its runtime dependencies are the shared libraries the program links
# (dpkg-shlibdeps reads them off the binary: libhdf5, libgmsh, libvtk, CHOLMOD, ... — not the -dev
# packages). The example scenes go to share/brash/examples/scenes with the meshes they name by
# relative path beside them (share/brash/meshes); the user docs to share/doc/brash; the Python
# module (python/CMakeLists.txt) to lib/python3/dist-packages/brash.
include(GNUInstallDirs)
install(TARGETS brash RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/apps/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/brash/examples/scenes
        FILES_MATCHING PATTERN "*.toml" PATTERN "runs" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/meshes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/brash/meshes)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png" PATTERN "data" EXCLUDE)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME brash)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "DEM ice acting on cylindrical offshore structures (DEM-FEM)")
set(CPACK_PACKAGE_DESCRIPTION
    "brash simulates ice acting on cylindrical offshore structures: a discrete-element ice module, a linear shell FEM cylinder and the coupling between them, run from TOML scenes; HDF5 histories and VTK (ParaView) output.")
set(CPACK_PACKAGE_CONTACT "brash developers <brash@users.noreply.github.com>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # brash_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# `import brash` (python/, in /usr/lib/python3/dist-packages) needs these at run time; the program does not.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3, python3-numpy, python3-h5py")
set(CPACK_STRIP_FILES ON)
include(CPack)
