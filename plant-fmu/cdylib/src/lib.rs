//! `libsuspensionplant.so`: the SuspensionPlant FMU's binary, the FMI 2.0 and FMI 3.0 C APIs generated over
//! [`suspension_plant::instance::Instance`]. The macro's wrappers forward each call unchanged to
//! `fmi_export::ffi`, whose unsafe blocks check the pointers; each wrapper's own block says so.

fmi_export::export_fmi2!(suspension_plant::instance::Instance);
fmi_export::export_fmi3!(suspension_plant::instance::Instance);
