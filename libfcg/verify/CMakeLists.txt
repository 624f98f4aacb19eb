# Verification layer: the grasp-wrench-space force-closure test and the
# Ferrari-Canny epsilon (ALGORITHM.md section 5). qhull_r stays private: no
# qhull type appears in these headers.
fcg_part(verify
  SOURCES options.cpp wrenches.cpp hull_margin.cpp origin_depth.cpp wrench_check.cpp
  DEPS fcg_common
  PRIVATE_DEPS Qhull::qhull_r)
