# Orientation stage (paper section 4.1, ALGORITHM.md section 1): which four
# friction cones span R^3, representative directions n*, independent cones
# T_i and their largest inscribed cones (n_f, beta), and V_e. Pure math on
# Eigen; the tiny LP is solved in simplex.cpp rather than by a new package.
fcg_part(orientation
  SOURCES input.cpp spanning.cpp tetra.cpp proposition1.cpp simplex.cpp canonical_order.cpp set_frame.cpp
          representative.cpp inscribed_cone.cpp independent_cones.cpp orientation.cpp
  DEPS fcg_common)
