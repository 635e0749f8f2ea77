"""From a vehicle spec to one symbolic model: the spec file, the layouts (single wheelset, trucks, wagon),
the structure block and the assembly of bodies, elements and contact."""
