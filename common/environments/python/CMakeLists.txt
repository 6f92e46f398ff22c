# Environments written in Python: the registration ("python") that every
# program knows, so configs naming one validate anywhere. Running one needs the
# embedded interpreter of common/python_host, which the executables link.
remps_environment(NAME python
  SRCS python_environment.cc
  HDRS python_environment.h)
