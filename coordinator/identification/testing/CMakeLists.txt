# Synthetic "measured" records and the fixtures the identification tests share. Linked by
# tests only (and tests/support), never by a library of the product.
sprung_folder_library(sprung_identification_testing LIBS sprung_identification
  sprung_in_process_evaluator sprung_sim sprung_common)
