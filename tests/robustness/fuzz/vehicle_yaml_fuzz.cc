// Fuzzes the vehicle spec reader (catalog files and users' own vehicles).
#include "models/vehicle_spec.h"
#include "tests/robustness/fuzz/fuzz_target.h"

INGRESS_FUZZ_TARGET(VehicleYaml) {
  (void)models::LoadVehicleFile(InputAsFile(data, size, ".yaml"));
}
