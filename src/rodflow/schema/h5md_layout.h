// Object and attribute names of the trajectory file (docs/trajectory-schema.md; the layout is
// summarised in h5md_file.h): the one place they are spelled, shared by the header, time-series,
// reader and writer parts of the codec.
#pragma once

namespace rodflow::schema::h5md {

// Groups.
inline constexpr const char* kH5md = "/h5md";
inline constexpr const char* kAuthor = "author";
inline constexpr const char* kCreator = "creator";
inline constexpr const char* kModule = "/h5md/modules/rodflow";
inline constexpr const char* kModuleBelowH5md = "modules/rodflow";
inline constexpr const char* kUnitsModule = "/h5md/modules/units";
inline constexpr const char* kUnitsModuleBelowH5md = "modules/units";
inline constexpr const char* kClumps = "/particles/clumps";
inline constexpr const char* kBox = "box";
inline constexpr const char* kBoxEdges = "box/edges";
inline constexpr const char* kTemplates = "/templates";
inline constexpr const char* kWalls = "/walls";
inline constexpr const char* kObservables = "/observables";
inline constexpr const char* kScene = "/parameters/scene";
inline constexpr const char* kProvenance = "/parameters/provenance";

// Time-dependent elements of /particles/clumps and of each wall, and the datasets of a series.
inline constexpr const char* kPosition = "position";
inline constexpr const char* kVelocity = "velocity";
inline constexpr const char* kOrientation = "orientation";
inline constexpr const char* kAngularVelocity = "angular_velocity";
inline constexpr const char* kImage = "image";
inline constexpr const char* kForce = "force";
inline constexpr const char* kStep = "step";
inline constexpr const char* kTime = "time";
inline constexpr const char* kValue = "value";

// Time-independent datasets of /particles/clumps, the box and the templates.
inline constexpr const char* kId = "id";
inline constexpr const char* kSpecies = "species";
inline constexpr const char* kMass = "mass";
inline constexpr const char* kInertia = "inertia";
inline constexpr const char* kOrigin = "origin";
inline constexpr const char* kOffsets = "offsets";
inline constexpr const char* kRadii = "radii";

// Attributes.
inline constexpr const char* kVersion = "version";  // /h5md [1,1]; the module [major, minor]
inline constexpr const char* kName = "name";        // author, creator
inline constexpr const char* kUnit = "unit";        // H5MD units module: on value, time and datasets
inline constexpr const char* kSystem = "system";    // the units module's unit system
inline constexpr const char* kSiSuffix = "_si";     // units module: <symbol>_si = "0.002 m"
inline constexpr const char* kFramesCommitted = "frames_committed";
inline constexpr const char* kDimension = "dimension";
inline constexpr const char* kBoundary = "boundary";
inline constexpr const char* kOrder = "order";  // /walls, /observables: names in order
inline constexpr const char* kAspectRatio = "aspect_ratio";
inline constexpr const char* kDiameter = "diameter";
inline constexpr const char* kSpheres = "spheres";
inline constexpr const char* kVolume = "volume";
inline constexpr const char* kMassRatio = "mass_ratio";
inline constexpr const char* kRule = "rule";
inline constexpr const char* kKind = "kind";
inline constexpr const char* kDescription = "description";
inline constexpr const char* kGeometry = "geometry";
inline constexpr const char* kToml = "toml";
inline constexpr const char* kNumberKeys = "number_keys";
inline constexpr const char* kStringKeys = "string_keys";
inline constexpr const char* kSource = "source";
inline constexpr const char* kCommandLine = "command_line";
inline constexpr const char* kCodeVersion = "code_version";
inline constexpr const char* kCreated = "created";
inline constexpr const char* kNotes = "notes";
inline constexpr const char* kInputPaths = "input_paths";
inline constexpr const char* kInputSha256 = "input_sha256";
inline constexpr const char* kInputBytes = "input_bytes";

}  // namespace rodflow::schema::h5md
