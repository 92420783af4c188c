/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphH5PartWriter.H"
#include "atomicTextFile.H"

#include <hdf5.h>

#include <algorithm>
#include <stdexcept>
#include <sys/stat.h>

namespace
{

void check(const bool ok, const std::string& what)
{
    if (!ok)
    {
        throw std::runtime_error("HDF5: " + what);
    }
}


bool exists(const std::string& path)
{
    struct stat st;
    return stat(path.c_str(), &st) == 0;
}


//- Where this rank's rows go in a dataset, and how they are written
struct rows
{
    //- Rows of the dataset over all ranks
    hsize_t total;
    //- This rank's ranges of rows: first row and count
    std::vector<std::pair<hsize_t, hsize_t>> ranges;
    //- Dataset transfer properties (collective in parallel)
    hid_t transfer;
};


//- A chunked, compressed dataset in group: rows.total rows of cols values
//  each, this rank's values (its ranges' rows in turn) written into it
template<class Value>
void writeDataset
(
    const hid_t group,
    const char* name,
    const hid_t type,
    const std::vector<Value>& values,
    const rows& where,
    const hsize_t cols = 1
)
{
    const hsize_t dims[2] = {where.total, cols};
    const int rank = cols == 1 ? 1 : 2;
    const hid_t space = H5Screate_simple(rank, dims, nullptr);
    const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
    if (dims[0] > 0)
    {
        const hsize_t chunk[2] = {std::min<hsize_t>(dims[0], 65536), cols};
        H5Pset_chunk(props, rank, chunk);
        H5Pset_shuffle(props);
        H5Pset_deflate(props, 4);
    }
    const hid_t set =
        H5Dcreate2(group, name, type, space, H5P_DEFAULT, props, H5P_DEFAULT);
    check(set >= 0, std::string("cannot create dataset ") + name);
    if (dims[0] > 0)
    {
        // Every rank takes part, with its rows or with none
        const hsize_t local[2] = {values.size()/cols, cols};
        const hid_t memory = H5Screate_simple(rank, local, nullptr);
        H5Sselect_none(space);
        for (const auto& r : where.ranges)
        {
            if (r.second == 0) continue;
            const hsize_t start[2] = {r.first, 0};
            const hsize_t count[2] = {r.second, cols};
            H5Sselect_hyperslab
            (
                space, H5S_SELECT_OR, start, nullptr, count, nullptr
            );
        }
        if (local[0] == 0)
        {
            H5Sselect_none(memory);
        }
        check
        (
            H5Dwrite(set, type, memory, space, where.transfer, values.data())
         >= 0,
            std::string("cannot write dataset ") + name
        );
        H5Sclose(memory);
    }
    H5Dclose(set);
    H5Pclose(props);
    H5Sclose(space);
}


struct stepVisit
{
    std::vector<Foam::sphSeriesEntry> steps;
};


herr_t visitGroup(hid_t file, const char* name, const H5L_info_t*, void* data)
{
    const std::string group(name);
    if (group.compare(0, 5, "Step#") != 0)
    {
        return 0;
    }
    Foam::sphSeriesEntry e{0, group, 0};
    const hid_t g = H5Gopen2(file, name, H5P_DEFAULT);
    const hid_t attr = H5Aopen(g, "TimeValue", H5P_DEFAULT);
    H5Aread(attr, H5T_NATIVE_DOUBLE, &e.time);
    H5Aclose(attr);
    const hid_t set = H5Dopen2(g, "x", H5P_DEFAULT);
    const hid_t space = H5Dget_space(set);
    e.n = H5Sget_simple_extent_npoints(space);
    H5Sclose(space);
    H5Dclose(set);
    H5Gclose(g);
    static_cast<stepVisit*>(data)->steps.push_back(e);
    return 0;
}


int stepNumber(const Foam::sphSeriesEntry& e)
{
    return std::stoi(e.file.substr(5));
}


//- The dataset of component d of a shown array: a scalar under its own
//  name, a vector as its components (U as Ux, Uy, Uz, H5Part's names)
std::string componentName(const Foam::sphParticleArray& field, const int d)
{
    return field.nComponents == 1 ? field.name : field.name + "xyz"[d];
}

}


Foam::sphH5PartWriter::stepLayout Foam::sphH5PartWriter::serialLayout
(
    const std::string& path,
    const std::vector<sphParticleArrays>& sets
)
{
    const std::vector<sphSeriesEntry> before = steps(path, 1e300);
    stepLayout layout;
    layout.number = before.empty() ? 0 : stepNumber(before.back()) + 1;
    layout.create = !exists(path);
    layout.parallel = false;
    for (const auto& s : sets)
    {
        layout.offset.push_back(0);
        layout.total.push_back(s.n);
    }
    return layout;
}


Foam::sphSeriesEntry Foam::sphH5PartWriter::appendStep
(
    const std::string& path,
    const double time,
    const std::vector<sphParticleArrays>& sets,
    const stepLayout& layout
)
{
    const std::string groupName = "Step#" + std::to_string(layout.number);

    const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
    const hid_t transfer = H5Pcreate(H5P_DATASET_XFER);
    if (layout.parallel)
    {
        // One file written by every rank through MPI-IO (collective,
        // which compressed datasets need)
        check
        (
            H5Pset_fapl_mpio(access, MPI_COMM_WORLD, MPI_INFO_NULL) >= 0,
            "no MPI-IO file access for " + path
        );
        H5Pset_dxpl_mpio(transfer, H5FD_MPIO_COLLECTIVE);
    }
    const hid_t file =
        layout.create
      ? H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, access)
      : H5Fopen(path.c_str(), H5F_ACC_RDWR, access);
    check(file >= 0, "cannot open " + path);

    const hid_t group = H5Gcreate2
    (
        file, groupName.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT
    );
    check(group >= 0, "cannot create " + groupName + " in " + path);

    const hid_t scalar = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2
    (
        group, "TimeValue", H5T_NATIVE_DOUBLE, scalar, H5P_DEFAULT, H5P_DEFAULT
    );
    H5Awrite(attr, H5T_NATIVE_DOUBLE, &time);
    H5Aclose(attr);
    H5Sclose(scalar);

    // The sets one after the other, each rank's part of a set at its
    // offset in it
    rows where{0, {}, transfer};
    std::size_t local = 0;
    for (std::size_t k = 0; k < sets.size(); ++k)
    {
        where.ranges.push_back({where.total + layout.offset[k], sets[k].n});
        where.total += layout.total[k];
        local += sets[k].n;
    }

    std::vector<double> v(local);
    // Component d of the values(set) of every set, stride per particle
    auto component = [&](auto&& values, int d, int stride)
    {
        std::size_t k = 0;
        for (const auto& s : sets)
        {
            const double* x = values(s);
            for (std::size_t i = 0; i < s.n; ++i) v[k++] = x[stride*i + d];
        }
        return v;
    };
    auto position = [](const sphParticleArrays& s) { return s.position; };
    writeDataset(group, "x", H5T_NATIVE_DOUBLE, component(position, 0, 3), where);
    writeDataset(group, "y", H5T_NATIVE_DOUBLE, component(position, 1, 3), where);
    writeDataset(group, "z", H5T_NATIVE_DOUBLE, component(position, 2, 3), where);
    // The positions once more as rows (x y z): what the .xmf's XYZ geometry
    // reads, the one ParaView's Xdmf3 readers take (with X_Y_Z they read
    // no points)
    {
        std::vector<double> xyz(3*local);
        std::size_t k = 0;
        for (const auto& s : sets)
        {
            for (std::size_t i = 0; i < 3*s.n; ++i) xyz[k++] = s.position[i];
        }
        writeDataset(group, "xyz", H5T_NATIVE_DOUBLE, xyz, where, 3);
    }
    // The arrays the field table shows, by component
    for (std::size_t f = 0; sets.size() && f < sets[0].fields.size(); ++f)
    {
        const sphParticleArray& field = sets[0].fields[f];
        auto values = [f](const sphParticleArrays& s)
        {
            return s.fields[f].values;
        };
        for (int d = 0; d < field.nComponents; ++d)
        {
            writeDataset(group, componentName(field, d).c_str(), H5T_NATIVE_DOUBLE, component(values, d, field.nComponents), where);
        }
    }

    std::vector<int> ids(local), types(local);
    std::size_t k = 0;
    for (const auto& s : sets)
    {
        for (std::size_t i = 0; i < s.n; ++i, ++k)
        {
            ids[k] = s.id[i];
            types[k] = s.type;
        }
    }
    writeDataset(group, "id", H5T_NATIVE_INT, ids, where);
    writeDataset(group, "type", H5T_NATIVE_INT, types, where);

    H5Gclose(group);
    check(H5Fclose(file) >= 0, "cannot close " + path);
    H5Pclose(transfer);
    H5Pclose(access);
    return sphSeriesEntry{time, groupName, std::size_t(where.total)};
}


std::vector<Foam::sphSeriesEntry> Foam::sphH5PartWriter::steps
(
    const std::string& path,
    const double keepUntil
)
{
    stepVisit visit;
    if (!exists(path))
    {
        return visit.steps;
    }
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    check(file >= 0, "cannot open " + path);
    H5Literate(file, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, visitGroup, &visit);
    std::sort
    (
        visit.steps.begin(), visit.steps.end(),
        [](const sphSeriesEntry& a, const sphSeriesEntry& b)
        { return stepNumber(a) < stepNumber(b); }
    );
    std::vector<sphSeriesEntry> kept;
    for (const auto& e : visit.steps)
    {
        if (e.time > keepUntil)
        {
            H5Ldelete(file, e.file.c_str(), H5P_DEFAULT);
        }
        else
        {
            kept.push_back(e);
        }
    }
    H5Fclose(file);
    return kept;
}


void Foam::sphH5PartWriter::writeXdmf
(
    const std::string& xmfPath,
    const std::string& h5File,
    const std::vector<sphSeriesEntry>& steps,
    const std::vector<sphParticleArray>& fields
)
{
    // The datasets appendStep writes: the shown arrays by component, id
    // and type
    std::vector<std::string> names;
    for (const sphParticleArray& f : fields)
    {
        for (int d = 0; d < f.nComponents; ++d)
        {
            names.push_back(componentName(f, d));
        }
    }
    names.push_back("id");
    names.push_back("type");
    writeAtomically(xmfPath, [&](std::ostream& os)
    {
        os  << "<?xml version=\"1.0\" ?>\n"
            << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
            << "<Xdmf Version=\"2.0\">\n <Domain>\n"
            << "  <Grid Name=\"sphFoam\" GridType=\"Collection\""
            << " CollectionType=\"Temporal\">\n";
        for (const auto& s : steps)
        {
            auto item = [&](const std::string& set, const char* type)
            {
                os  << "      <DataItem Dimensions=\"" << s.n << "\""
                    << " NumberType=\"" << type << "\" Precision=\""
                    << (type[0] == 'I' ? 4 : 8) << "\" Format=\"HDF\">"
                    << h5File << ":/" << s.file << "/" << set
                    << "</DataItem>\n";
            };
            os  << "   <Grid Name=\"" << s.file << "\" GridType=\"Uniform\">\n"
                << "    <Time Value=\"" << s.time << "\"/>\n"
                << "    <Topology TopologyType=\"Polyvertex\""
                << " NumberOfElements=\"" << s.n << "\""
                << " NodesPerElement=\"1\"/>\n"
                << "    <Geometry GeometryType=\"XYZ\">\n"
                << "      <DataItem Dimensions=\"" << s.n << " 3\""
                << " NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
                << h5File << ":/" << s.file << "/xyz</DataItem>\n"
                << "    </Geometry>\n";
            for (const std::string& name : names)
            {
                const bool integer = name == "id" || name == "type";
                os  << "    <Attribute Name=\"" << name << "\""
                    << " AttributeType=\"Scalar\" Center=\"Node\">\n";
                item(name, integer ? "Int" : "Float");
                os  << "    </Attribute>\n";
            }
            os  << "   </Grid>\n";
        }
        os  << "  </Grid>\n </Domain>\n</Xdmf>\n";
    });
}
