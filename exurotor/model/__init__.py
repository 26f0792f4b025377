"""Model layer: materials, shaft elements, discs, bearings, rotor assembly, TOML I/O (no exudyn)."""
