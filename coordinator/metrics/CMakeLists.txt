# Prometheus-style metrics: counters, gauges and fixed-bucket histograms in a registry that
# renders the text exposition format. No dependency on the HTTP server that serves it.
sprung_folder_library(sprung_metrics LIBS sprung_common absl::strings absl::synchronization)
