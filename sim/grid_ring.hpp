// The cells of one ring of a square search on a grid of cells, shared by the
// cell-list search (cell_list.cpp) and the 40-bit model's candidate search
// (fixed40_candidates.cpp): ring 0 is the point's own cell, ring r the border
// of the (2r + 1)-cell square about it. Only the cells inside the grid are
// visited, so a ring far past the grid's edges costs nothing.
#pragma once

namespace maniac::sim {

// Calls cell(gx, gy) for each cell of ring `ring` about (cx, cy) on an nx by
// ny grid, row by row from the lowest, left to right.
template <class Cell>
void for_each_cell_of_ring(int cx, int cy, int ring, int nx, int ny, Cell&& cell) {
  const int last_row = cy + ring < ny - 1 ? cy + ring : ny - 1, last_column = cx + ring < nx - 1 ? cx + ring : nx - 1;
  for (int gy = cy - ring > 0 ? cy - ring : 0; gy <= last_row; ++gy) {
    // Inside the square's border rows only its two side columns belong to the ring.
    const bool edge_row = gy == cy - ring || gy == cy + ring;
    const int step = (edge_row || ring == 0) ? 1 : 2 * ring;
    int gx = cx - ring;
    if (gx < 0) gx += (-gx + step - 1) / step * step;  // the first in the grid
    for (; gx <= last_column; gx += step) cell(gx, gy);
  }
}

}  // namespace maniac::sim
