find_package(prometheus-cpp REQUIRED)

# A run's figures as Prometheus metrics (from the processes' reports) and the
# HTTP endpoint that serves them.
remps_library(NAME remps_deploy_monitoring
  SRCS run_metrics.cc metrics_endpoint.cc
  HDRS run_metrics.h metrics_endpoint.h
  DEPS remps::transport prometheus-cpp::core
  PRIVATE_DEPS prometheus-cpp::pull)

remps_test(NAME monitoring_test
  SRCS run_metrics_test.cc
  DEPS remps::deploy::monitoring)
