specimen: {shape: packing, file: packing.csv, platen_thickness: 0.01}
material: {mtl: {enabled: false, frame: paper_literal}}
targets: {compressive_strength: 50e6, ductility_D05: 1.5}
