/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphVTKWriter.H"
#include "atomicTextFile.H"

#include <vtkCellArray.h>
#include <array>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace
{

//- The array of every set given by values(set), as one VTK array
template<class ArrayType, class Values>
void addArray
(
    vtkPolyData* pd,
    const std::string& name,
    const int nComp,
    const std::vector<Foam::sphParticleArrays>& sets,
    Values&& values
)
{
    vtkNew<ArrayType> a;
    a->SetName(name.c_str());
    a->SetNumberOfComponents(nComp);
    std::size_t total = 0;
    for (const auto& s : sets) total += s.n;
    a->SetNumberOfTuples(total);
    std::size_t k = 0;
    for (const auto& s : sets)
    {
        const auto* v = values(s);
        for (std::size_t i = 0; i < s.n*nComp; ++i)
        {
            a->SetValue(k++, v[i]);
        }
    }
    pd->GetPointData()->AddArray(a);
}

}


void Foam::sphVTKWriter::writeVtp
(
    const std::string& path,
    const double time,
    const std::vector<sphParticleArrays>& sets
)
{
    std::size_t total = 0;
    for (const auto& s : sets) total += s.n;

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(total);
    vtkNew<vtkCellArray> vertices;
    vtkNew<vtkIntArray> type;
    type->SetName("type");
    type->SetNumberOfTuples(total);

    vtkIdType k = 0;
    for (const auto& s : sets)
    {
        for (std::size_t i = 0; i < s.n; ++i, ++k)
        {
            points->SetPoint(k, s.position + 3*i);
            vertices->InsertNextCell(1, &k);
            type->SetValue(k, s.type);
        }
    }

    vtkNew<vtkPolyData> pd;
    pd->SetPoints(points);
    pd->SetVerts(vertices);
    pd->GetPointData()->AddArray(type);
    addArray<vtkIntArray>
    (
        pd, "id", 1, sets, [](const sphParticleArrays& s) { return s.id; }
    );
    // The arrays the field table shows, the same in every set
    for (std::size_t f = 0; sets.size() && f < sets[0].fields.size(); ++f)
    {
        addArray<vtkDoubleArray>
        (
            pd, sets[0].fields[f].name, sets[0].fields[f].nComponents, sets,
            [f](const sphParticleArrays& s) { return s.fields[f].values; }
        );
    }

    vtkNew<vtkDoubleArray> timeValue;
    timeValue->SetName("TimeValue");
    timeValue->InsertNextValue(time);
    pd->GetFieldData()->AddArray(timeValue);

    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(pd);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    if (!writer->Write())
    {
        throw std::runtime_error("cannot write " + path);
    }
}


void Foam::sphVTKWriter::writePvtp
(
    const std::string& path,
    const std::vector<std::string>& pieces,
    const std::vector<sphParticleArray>& fields
)
{
    // The arrays of writeVtp, by name, VTK type and components
    std::vector<std::array<std::string, 3>> arrays
    {
        {"type", "Int32", "1"},
        {"id", "Int32", "1"}
    };
    for (const sphParticleArray& f : fields)
    {
        arrays.push_back({f.name, "Float64", std::to_string(f.nComponents)});
    }
    writeAtomically(path, [&](std::ostream& os)
    {
        os  << "<?xml version=\"1.0\"?>\n"
            << "<VTKFile type=\"PPolyData\" version=\"1.0\""
            << " byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
            << "  <PPolyData GhostLevel=\"0\">\n"
            << "    <PPointData>\n";
        for (const auto& a : arrays)
        {
            os  << "      <PDataArray type=\"" << a[1] << "\" Name=\"" << a[0]
                << "\" NumberOfComponents=\"" << a[2] << "\"/>\n";
        }
        os  << "    </PPointData>\n"
            << "    <PPoints>\n"
            << "      <PDataArray type=\"Float64\" Name=\"Points\""
            << " NumberOfComponents=\"3\"/>\n"
            << "    </PPoints>\n";
        for (const auto& piece : pieces)
        {
            os  << "    <Piece Source=\"" << piece << "\"/>\n";
        }
        os  << "  </PPolyData>\n</VTKFile>\n";
    });
}


void Foam::sphVTKWriter::writePvd
(
    const std::string& path,
    const std::vector<sphSeriesEntry>& entries
)
{
    writeAtomically(path, [&](std::ostream& os)
    {
        os  << "<?xml version=\"1.0\"?>\n"
            << "<VTKFile type=\"Collection\" version=\"0.1\">\n"
            << "  <Collection>\n";
        for (const auto& e : entries)
        {
            os  << "    <DataSet timestep=\"" << e.time
                << "\" group=\"\" part=\"0\" file=\"" << e.file << "\"/>\n";
        }
        os  << "  </Collection>\n</VTKFile>\n";
    });
}


std::vector<Foam::sphSeriesEntry> Foam::sphVTKWriter::readPvd
(
    const std::string& path
)
{
    std::vector<sphSeriesEntry> entries;
    std::ifstream is(path);
    std::string line;
    while (std::getline(is, line))
    {
        const auto t = line.find("timestep=\"");
        const auto f = line.find("file=\"");
        if (t == std::string::npos || f == std::string::npos) continue;
        sphSeriesEntry e;
        e.time = std::stod(line.substr(t + 10));
        const auto end = line.find('"', f + 6);
        e.file = line.substr(f + 6, end - f - 6);
        e.n = 0;
        entries.push_back(e);
    }
    return entries;
}
