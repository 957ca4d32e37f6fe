//! `libsuspensionplant.so`: the SuspensionPlant FMU's binary, the FMI 2.0 C API generated over
//! [`suspension_plant::instance::Instance`] (all its unsafe code is in `fmi_export::ffi`).

fmi_export::export_fmi2!(suspension_plant::instance::Instance);
