# Model identification from measured records (docs/identification.md): fit, diagnose the
# residual, add the missing effect, refit; virtual iteration of inputs. This folder is the
# engine: it runs through the Evaluator seam (in-process or on workers) and knows nothing of
# protobuf or the worker service (tests/layering_test.cc checks both). io/ converts specs and
# writes results and reports; testing/ makes the synthetic records the tests fit.
sprung_folder_library(sprung_identification LIBS sprung_evaluator sprung_algorithms sprung_sim
  sprung_common sprung_text Eigen3::Eigen
  TEST_LIBS sprung_identification_testing sprung_identification_io sprung_in_process_evaluator)
add_subdirectory(io)
add_subdirectory(testing)
