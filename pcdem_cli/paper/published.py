"""What Pieralisi, Cavalaro & Aguado publish, in one place: the numbers ``pcdem paper`` sets
pcdem's beside. Section and table numbers are the paper's."""

from ..analysis.validation import GLASS_MASS_KG, GLASS_POROSITY, POROSITY_TOLERANCE
from ..calibrate.shyshko import PAPER_R2, TABLE2

#: Table 1: cement / aggregate mass of each mix
P_OVER_A = {"G015": 0.15, "G017": 0.17, "G020": 0.20, "G022": 0.22, "Ca029": 0.29,
            "Cb029": 0.29}
#: Table 3: paste thickness coefficient α_eq (G350...G500 are the four glass mixes in order)
ALPHA_EQ = {"G015": 0.0755, "G017": 0.0854, "G020": 0.0952, "G022": 0.1048, "Ca029": 0.1372,
            "Cb029": 0.1372}
#: Table 3: the scaling K of the paste law
K = 1000.0
#: §2.1: densities of the aggregates (kg/m³)
GLASS_DENSITY = 2570.0
LIMESTONE_DENSITY = 2640.0
#: §3.1, §3.2: specimens averaged per mix
SPECIMENS = {"glass": 5, "limestone": 3}

__all__ = ["ALPHA_EQ", "GLASS_DENSITY", "GLASS_MASS_KG", "GLASS_POROSITY", "K",
           "LIMESTONE_DENSITY", "PAPER_R2", "POROSITY_TOLERANCE", "P_OVER_A", "SPECIMENS",
           "TABLE2"]
