# flapfarm_opt: surrogate, design space, objectives, Ipopt and NLopt drivers, Pareto tools.
add_library(flapfarm_opt STATIC
  dependency_versions.cc
  design_space.cc
  floating_design_problem.cc
  floating_surrogate.cc
  floating_system_loads.cc
  ipopt_driver.cc
  layout_problem.cc
  nlopt_driver.cc
  nlp_problem.cc
  objectives.cc
  pareto.cc
  radiation_state_space.cc
  separation_regression.cc
  spline.cc
  surrogate.cc)
add_library(flapfarm::opt ALIAS flapfarm_opt)
target_link_libraries(flapfarm_opt
  PUBLIC flapfarm::hydro flapfarm::cost Eigen3::Eigen
  PRIVATE PkgConfig::IPOPT NLopt::nlopt Ceres::ceres)
flapfarm_target_defaults(flapfarm_opt)
