// SPDX-License-Identifier: Apache-2.0
#include "ocio_colour_space.hpp"

#include <cmath>

#include "radiance/colour_space.hpp"

namespace radiance::ocio_detail {

namespace {

OCIO::MatrixTransformRcPtr matrix_transform(const Matrix3& m) {
    const double m44[16] = {m[0], m[1], m[2], 0, m[3], m[4], m[5], 0,
                            m[6], m[7], m[8], 0, 0,    0,    0,    1};
    auto t = OCIO::MatrixTransform::Create();
    t->setMatrix(m44);
    return t;
}

// The sRGB curve, forward = decoding (encoded -> linear), as OCIO defines the transform.
OCIO::ExponentWithLinearTransformRcPtr srgb_decoding() {
    auto t = OCIO::ExponentWithLinearTransform::Create();
    t->setGamma({2.4, 2.4, 2.4, 1.0});
    t->setOffset({0.055, 0.055, 0.055, 0.0});
    return t;
}

OCIO::ConstTransformRcPtr inverse_of(const OCIO::ConstTransformRcPtr& t) {
    auto copy = t->createEditableCopy();
    copy->setDirection(copy->getDirection() == OCIO::TRANSFORM_DIR_INVERSE
                           ? OCIO::TRANSFORM_DIR_FORWARD
                           : OCIO::TRANSFORM_DIR_INVERSE);
    return copy;
}

// Matrix from a definition's values to the anchor's RGB.
Matrix3 to_anchor(const ColourSpaceDefinition& definition, const Anchor& anchor) {
    // Definitions are validated when made (colour_space_definition_for/_named refuse
    // chromaticities that define no space), so the matrix exists.
    const Matrix3 to_xyz =
        definition.primaries ? *rgb_to_xyz_d65(*definition.primaries) : matrix3::kIdentity;
    return matrix3::multiply(anchor.from_xyz_d65, to_xyz);
}

bool is_identity(const Matrix3& m) {
    for (int i = 0; i < 9; ++i)
        if (std::abs(m[i] - matrix3::kIdentity[i]) > 1e-15) return false;
    return true;
}

#if OCIO_VERSION_HEX < 0x02020000
// OpenColorIO's built-in configs arrived in 2.2, and 2.1 reads config files of profile 2.1 at
// most (it refuses the 2.5 profile of today's ocio://default). The built-in configs of a newer
// OCIO include ones of profile 2.1, the v1.0.0 cg and studio configs: name the one that matches
// the request, and the one-line export, so the refusal shows the way that works.
Status builtin_config_refusal(const std::string& uri) {
    const bool studio = uri.find("studio") != std::string::npos;
    const std::string loadable =
        std::string(studio ? "studio" : "cg") + "-config-v1.0.0_aces-v1.3_ocio-v2.1";
    return Status::failure(
        ErrorKind::Unsupported,
        uri +
            ": this build's OpenColorIO " OCIO_VERSION
            " has no built-in configs (ocio:// needs OpenColorIO 2.2 or later) and reads config "
            "files of profile 2.1 at most, as ocio://" +
            loadable +
            " is; export that one with a newer OpenColorIO (pip install opencolorio) and pass "
            "the file: python3 -c \"import PyOpenColorIO as ocio; "
            "ocio.Config.CreateFromFile('ocio://" +
            loadable + "').serialize('" + loadable + ".ocio')\"");
}
#endif

}  // namespace

Anchor reference_anchor() { return {"CIE XYZ-D65 - Scene-referred", nullptr, matrix3::kIdentity}; }

Status find_anchor(const OCIO::Config& config, Anchor* out) {
    for (const AnchorSpace& candidate : anchor_spaces()) {
        auto space = config.getColorSpace(candidate.name);
        if (!space || space->isData() ||
            space->getReferenceSpaceType() != OCIO::REFERENCE_SPACE_SCENE)
            continue;
        Anchor anchor;
        anchor.name = space->getName();
        if (auto to = space->getTransform(OCIO::COLORSPACE_DIR_TO_REFERENCE))
            anchor.to_reference = to;
        else if (auto from = space->getTransform(OCIO::COLORSPACE_DIR_FROM_REFERENCE))
            anchor.to_reference = inverse_of(from);
        if (candidate.primaries)
            anchor.from_xyz_d65 = *matrix3::invert(*rgb_to_xyz_d65(*candidate.primaries));
        *out = anchor;
        return {};
    }
    return Status::failure(
        ErrorKind::Unsupported,
        "the config has no colour space to attach Radiance's spaces to (it needs "
        "an aces_interchange role, lin_ciexyzd65_scene or lin_rec709)");
}

bool config_resolves(const OCIO::Config& config, const ColourSpaceDefinition& definition) {
    if (config.getColorSpace(definition.name.c_str())) return true;
    for (const auto& alias : definition.aliases)
        if (config.getColorSpace(alias.c_str())) return true;
    return false;
}

OCIO::ColorSpaceRcPtr make_colour_space(const ColourSpaceDefinition& definition,
                                        const Anchor& anchor, const OCIO::Config& config) {
    auto space = OCIO::ColorSpace::Create(OCIO::REFERENCE_SPACE_SCENE);
    space->setName(definition.name.c_str());
    for (const auto& alias : definition.aliases)
        if (!config.getColorSpace(alias.c_str())) space->addAlias(alias.c_str());
    space->setFamily(definition.family.c_str());
    space->setDescription(definition.description.c_str());
    space->setBitDepth(OCIO::BIT_DEPTH_F32);
    space->setEncoding(definition.encoding == ColourEncoding::Linear ? "scene-linear"
                                                                     : "sdr-video");

    auto group = OCIO::GroupTransform::Create();
    if (definition.encoding == ColourEncoding::SrgbCurve) group->appendTransform(srgb_decoding());
    const Matrix3 matrix = to_anchor(definition, anchor);
    if (!is_identity(matrix)) group->appendTransform(matrix_transform(matrix));
    if (anchor.to_reference) group->appendTransform(anchor.to_reference->createEditableCopy());

    if (group->getNumTransforms() == 1)
        space->setTransform(group->getTransform(0), OCIO::COLORSPACE_DIR_TO_REFERENCE);
    else if (group->getNumTransforms() > 1)
        space->setTransform(group, OCIO::COLORSPACE_DIR_TO_REFERENCE);
    return space;
}

OCIO::ConfigRcPtr editable_copy(const OCIO::ConstConfigRcPtr& config) {
    auto copy = config->createEditableCopy();
    copy->setDefaultViewTransformName(config->getDefaultViewTransformName());
    return copy;
}

Status load_config(const std::string& path_or_uri, OCIO::ConstConfigRcPtr* out) {
    if (path_or_uri.empty()) {
        *out = make_radiance_config();
        return {};
    }
#if OCIO_VERSION_HEX < 0x02020000
    if (path_or_uri.rfind("ocio://", 0) == 0) return builtin_config_refusal(path_or_uri);
#endif
    return guard_ocio(path_or_uri, [&]() -> Status {
        *out = OCIO::Config::CreateFromFile(path_or_uri.c_str());
        return {};
    });
}

}  // namespace radiance::ocio_detail
