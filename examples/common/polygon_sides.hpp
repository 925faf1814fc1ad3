#pragma once
// The side counts of RegularPolygon<N> that the programs instantiate
// (gouge-shear, gouge-reproduce, the Python module): one list, so that they
// accept the same shapes.
#define GOUGE_POLYGON_SIDES 3, 4, 5, 6, 7, 8, 10, 12, 15, 20, 30, 60
