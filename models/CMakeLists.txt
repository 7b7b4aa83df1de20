# models: airframe parameters, rotor geometry and mixer, motor, force model, and the
# analytical reference models. Pure math: Eigen only.
add_library(models
  airframe.cpp mixer.cpp motor.cpp rigid_body.cpp force_model.cpp
  newton_euler.cpp euler_lagrange.cpp hover_linear.cpp quasi_lpv.cpp)
target_include_directories(models PUBLIC ${QUADSIM_ROOT})
target_link_libraries(models PUBLIC Eigen3::Eigen)
