#include "telenano/physics/materials.hpp"

#include <array>
#include <cmath>
#include <string>

#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"

namespace telenano::physics {
namespace {

// Sources:
// [Hop10] M. A. Hopcroft, W. D. Nix, T. W. Kenny, "What is the Young's modulus
//         of silicon?", J. Microelectromech. Syst. 19 (2010) 229: E[110] = 169 GPa
//         (the paper's value); nu between 0.064 and 0.36 with direction, 0.28 an
//         isotropic average; the paper uses 0.3.
// [Pet82] K. E. Petersen, "Silicon as a mechanical material", Proc. IEEE 70
//         (1982) 420: yield/fracture strength Si 7 GPa, Si3N4 14 GPa, SiO2 8.4 GPa.
// [Ber97] L. Bergstrom, "Hamaker constants of inorganic materials", Adv. Colloid
//         Interface Sci. 70 (1997) 125: Si3N4 ~1.7e-19 J, SiO2 (amorphous)
//         6.5e-20 J, mica ~1.0e-19 J.
// [Isr11] J. Israelachvili, Intermolecular and Surface Forces, 3rd ed. (2011),
//         Table 13.2: Si ~1.9e-19 (Hamaker across vacuum, approximate),
//         polystyrene 6.5e-20 J, metals (Au, Ag, Cu) 2.5-4e-19 J.
// [MG93]  L. E. McNeil, M. Grimsditch, "Elastic moduli of muscovite mica",
//         J. Phys.: Condens. Matter 5 (1993) 1681: C33 = 61 GPa normal to the
//         cleavage plane (used here as the indentation modulus).
// [Bla70] O. L. Blakslee et al., "Elastic constants of compression-annealed
//         pyrolytic graphite", J. Appl. Phys. 41 (1970) 3373: C33 = 36.5 GPa.
// [Fused] Corning 7980 fused silica data sheet: E = 72.7 GPa, nu = 0.16, 2201 kg/m^3.
// [CRC]   CRC Handbook of Chemistry and Physics: Au E = 79 GPa, nu = 0.42,
//         19300 kg/m^3; densities of Si 2329, Si3N4 3170 (bulk), mica 2830,
//         graphite 2260, polystyrene 1050 kg/m^3.
// [PS]    Polymer Handbook (Brandrup, Immergut, 4th ed.): polystyrene E ~ 3.2 GPa,
//         nu ~ 0.34.
// [SiN]   Si3N4 films: E ~ 250-310 GPa by deposition (LPCVD ~290 GPa), nu ~ 0.27
//         (e.g. Khan et al., Mater. Lett. 59 (2005)); 290 GPa taken here.
// [GraA]  Graphite Hamaker constant ~2.4e-19 J across vacuum (Lifshitz estimates,
//         cf. Dagastine et al., J. Colloid Interface Sci. 231 (2000)); approximate.
// Objects (docs/objects.md; ../shared notes, section A):
// [Mu]    Nanoscale friction coefficients in air, ranges from the AFM pushing
//         literature (Au 0.2-0.5, polystyrene 0.3-0.6, SiO2 0.05-0.3, HOPG
//         ~0.01); the middle of each range is taken. Unverified against one
//         source: a scene that needs a measured value sets its own material.
// [Ruo]   Outer-shell tensile test of a multiwalled nanotube (Ruoff group;
//         M.-F. Yu et al., Science 287 (2000) 637): E = 1.1 TPa, strength
//         11-63 GPa, 6.3 % failure strain; E = 1 TPa taken (the usual
//         round value). Wall 0.34 nm: the graphite interlayer spacing, the
//         convention for a shell's thickness. Density of multiwalled tubes
//         ~2100 kg/m^3 (approximate); nu 0.2 (graphite in-plane, approximate).
//         Friction 0.1 on oxide substrates is an estimate inside the [Mu]
//         range for SiO2, not a measurement (tubes on graphite roll instead,
//         Falvo et al., Nature 397 (1999) 236).
// [Sto]   Stober silica colloids: taken as fused silica [Fused, Ber97]; their
//         density (~2000 kg/m^3) and modulus are somewhat lower.
constexpr std::array<Material, 11> kMaterials{{
    {"Si", "single-crystal silicon, [110] direction [Hop10, Pet82, Isr11, CRC]", 169e9, 0.28, 2329.0, 1.9e-19, 7.0e9,
     std::nullopt, std::nullopt, std::nullopt},
    {"Si3N4", "silicon nitride film, as on AFM probes [SiN, Pet82, Ber97, CRC]", 290e9, 0.27, 3170.0, 1.7e-19, 14.0e9,
     std::nullopt, std::nullopt, std::nullopt},
    {"SiO2", "fused silica / thermal oxide [Fused, Pet82, Ber97]", 72.7e9, 0.16, 2201.0, 6.5e-20, 8.4e9, std::nullopt,
     std::nullopt, std::nullopt},
    {"mica", "muscovite mica, normal to the cleavage plane [MG93, Ber97, CRC]", 61e9, 0.25, 2830.0, 1.0e-19,
     std::nullopt, std::nullopt, std::nullopt, std::nullopt},
    {"HOPG", "highly oriented pyrolytic graphite, normal to the basal plane [Bla70, GraA, CRC]", 36.5e9, 0.25, 2260.0,
     2.4e-19, std::nullopt, std::nullopt, std::nullopt, std::nullopt},
    {"Au", "polycrystalline gold [CRC, Isr11]", 79e9, 0.42, 19300.0, 4.0e-19, std::nullopt, std::nullopt, std::nullopt,
     std::nullopt},
    {"polystyrene", "glassy polystyrene [PS, Isr11, CRC]", 3.2e9, 0.34, 1050.0, 6.5e-20, std::nullopt, std::nullopt,
     std::nullopt, std::nullopt},
    {"gold", "gold colloid nanoparticles, as bulk gold [CRC, Isr11, Mu]", 79e9, 0.42, 19300.0, 4.0e-19, std::nullopt,
     0.35, std::nullopt, std::nullopt},
    {"latex", "polystyrene latex spheres [PS, Isr11, CRC, Mu]", 3.2e9, 0.34, 1050.0, 6.5e-20, std::nullopt, 0.45,
     std::nullopt, std::nullopt},
    {"silica", "silica colloid (Stober), as fused silica [Sto, Fused, Ber97, Mu]", 72.7e9, 0.16, 2201.0, 6.5e-20, 8.4e9,
     0.175, std::nullopt, std::nullopt},
    {"cnt", "multiwalled carbon nanotube [Ruo, GraA]", 1.0e12, 0.2, 2100.0, 2.4e-19, 63e9, 0.1, 0.063, 0.34e-9},
}};

}  // namespace

std::span<const Material> materials() noexcept { return kMaterials; }

const Material& material(std::string_view name) {
  for (const auto& m : kMaterials)
    if (m.name == name) return m;
  std::string known;
  for (const auto& m : kMaterials) known += (known.empty() ? "" : ", ") + std::string(m.name);
  throw InvalidParameter("material", name, "unknown; known materials: " + known);
}

double combined_hamaker(double a11, double a22) noexcept {
  return (a11 > 0.0 && a22 > 0.0) ? std::sqrt(a11 * a22) : 0.0;
}

double work_of_adhesion_from_hamaker(double hamaker) noexcept {
  constexpr double d0 = 0.165e-9;
  return hamaker > 0.0 ? hamaker / (12.0 * kPi * d0 * d0) : 0.0;
}

}  // namespace telenano::physics
