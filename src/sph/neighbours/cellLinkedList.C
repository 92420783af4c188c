/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "cellLinkedList.H"

Foam::cellLinkedList::cellLinkedList
(
    const boundBox& box,
    const scalar cellSize
)
:
    origin_(box.min()),
    cellSize_(cellSize),
    n_(1, 1, 1),
    nCells_(1),
    cellStart_()
{
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        const scalar span = box.max()[d] - box.min()[d];
        n_[d] = max(label(1), label(std::ceil(span/cellSize_)));
    }
    nCells_ = n_.x()*n_.y()*n_.z();
    cellStart_.setSize(nCells_ + 1, 0);
}


void Foam::cellLinkedList::build(sphParticles& particles, const bool sort)
{
    const label n = particles.size();
    labelList& cell = particles.cell;
    cell.setSize(n);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        cell[i] = cellIndex(particles.r[i]);
    }

    // Counting sort: cellStart holds the cell offsets
    cellStart_ = 0;
    for (label i = 0; i < n; ++i)
    {
        ++cellStart_[cell[i] + 1];
    }
    for (label c = 0; c < nCells_; ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }

    if (!sort)
    {
        return;
    }

    labelList next(SubList<label>(cellStart_, nCells_));
    labelList newToOld(n);
    for (label i = 0; i < n; ++i)
    {
        newToOld[next[cell[i]]++] = i;
    }

    // Within a cell by id: the order, and so every sum over neighbours,
    // is a function of the positions and ids alone, not of the history
    // (the same on any number of ranks, which hold different histories).
    // Insertion sort: a cell holds a few particles, mostly in order.
    const labelList& id = particles.id;
    for (label c = 0; c < nCells_; ++c)
    {
        label* first = newToOld.begin() + cellStart_[c];
        label* last = newToOld.begin() + cellStart_[c + 1];
        for (label* a = first + 1; a < last; ++a)
        {
            const label moved = *a;
            label* b = a;
            for (; b > first && id[*(b - 1)] > id[moved]; --b)
            {
                *b = *(b - 1);
            }
            *b = moved;
        }
    }

    bool sorted = true;
    for (label i = 0; i < n && sorted; ++i)
    {
        sorted = (newToOld[i] == i);
    }

    if (!sorted)
    {
        const labelList oldCell(cell);
        particles.reorder(newToOld);
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            cell[i] = oldCell[newToOld[i]];
        }
    }
}
