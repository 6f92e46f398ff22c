# `cpack` (in the build directory) makes remps_<version>_<arch>.deb: the four
# executables under /usr/bin and the shipped data under /usr/share/remps. Its
# shared-library dependencies are computed by dpkg-shlibdeps, so a cluster node
# installs the same build with `apt install ./remps_*.deb`; the commands the
# executables run (bash and openssl for `remps security`) are declared by hand.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME remps)
set(CPACK_PACKAGE_VENDOR "remps")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Configurable MDPs solved with REMPS: actors, learner and configurator over DDS")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "remps developers <remps@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "bash, openssl, python3 (>= 3.11), python3 (<< 3.12), python3-numpy")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "gnuplot-nox, prometheus, fastdds-tools")
include(CPack)
