#include "mrc/model/world_frame.h"

#include "mrc/util/error.h"

#include <algorithm>
#include <cctype>

namespace mrc {

const char* toString(UpAxis up) {
    switch (up) {
        case UpAxis::PosX: return "+x";
        case UpAxis::NegX: return "-x";
        case UpAxis::PosY: return "+y";
        case UpAxis::NegY: return "-y";
        case UpAxis::PosZ: return "+z";
        case UpAxis::NegZ: return "-z";
    }
    return "+y";
}

UpAxis upAxisFromString(const std::string& name) {
    std::string n;
    for (char c : name)
        if (!std::isspace(static_cast<unsigned char>(c))) n += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (n.size() == 1) n = "+" + n;
    for (UpAxis up : {UpAxis::PosX, UpAxis::NegX, UpAxis::PosY, UpAxis::NegY, UpAxis::PosZ, UpAxis::NegZ})
        if (n == toString(up)) return up;
    throw ParameterError("up axis '" + name + "' is not one of +x, -x, +y, -y, +z, -z");
}

Eigen::Vector3d upVector(UpAxis up) {
    switch (up) {
        case UpAxis::PosX: return Eigen::Vector3d::UnitX();
        case UpAxis::NegX: return -Eigen::Vector3d::UnitX();
        case UpAxis::PosY: return Eigen::Vector3d::UnitY();
        case UpAxis::NegY: return -Eigen::Vector3d::UnitY();
        case UpAxis::PosZ: return Eigen::Vector3d::UnitZ();
        case UpAxis::NegZ: return -Eigen::Vector3d::UnitZ();
    }
    return Eigen::Vector3d::UnitY();
}

Eigen::Matrix3d rotationToWorld(UpAxis up) {
    Eigen::Matrix3d r;
    switch (up) {
        case UpAxis::PosY: r.setIdentity(); break;
        case UpAxis::NegY: r << 1, 0, 0, 0, -1, 0, 0, 0, -1; break;
        case UpAxis::PosZ: r << 1, 0, 0, 0, 0, 1, 0, -1, 0; break;
        case UpAxis::NegZ: r << 1, 0, 0, 0, 0, -1, 0, 1, 0; break;
        case UpAxis::PosX: r << 0, -1, 0, 1, 0, 0, 0, 0, 1; break;
        case UpAxis::NegX: r << 0, 1, 0, -1, 0, 0, 0, 0, 1; break;
    }
    return r;
}

Transform importTransform(LengthUnit units, UpAxis up) {
    return Transform::fromQuaternionTranslation(Eigen::Quaterniond(rotationToWorld(up)), Eigen::Vector3d::Zero(), metresPerUnit(units));
}

}  // namespace mrc
