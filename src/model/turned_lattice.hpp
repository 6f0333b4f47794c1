#pragma once

#include "model/cg_model.hpp"

namespace tribosph::model {

/// One layer of a simple-cubic lattice of spacing `a` turned about z by `angle` (radians) through
/// the centre C of an nx × ny block of cells: the points C + R(angle) ((i + ½) a − C_x,
/// (j + ½) a − C_y) over all integers i, j, kept where they lie inside [0, nx a) × [0, ny a)
/// (the cell centre inside the block, slider.lattice_angle_deg). At angle 0 these are the
/// block's own nx ny cell centres. Points are in ascending (j, i) order; their layers are left
/// for the caller to set (k_lo, k_hi empty).
BodyColumns turned_layer(double a, long nx, long ny, double angle);

}  // namespace tribosph::model
