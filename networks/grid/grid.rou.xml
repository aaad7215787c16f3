<?xml version="1.0" encoding="UTF-8"?>
<!-- Default demand of the grid network. 300 veh/h per direction along each W-E street, 200 veh/h per direction along each S-N street, and 60 veh/h on four turning routes.
     Vehicle type: SUMO's passenger-car defaults (Krauss model), written out. -->
<routes>
    <vType id="car" vClass="passenger" accel="2.6" decel="4.5" emergencyDecel="9" sigma="0.5" length="5" minGap="2.5" maxSpeed="33.33" width="1.8"/>
    <route id="r_row0_we" edges="Aw2A A2B B2Be"/>
    <route id="r_row0_ew" edges="Be2B B2A A2Aw"/>
    <route id="r_row1_we" edges="Cw2C C2D D2De"/>
    <route id="r_row1_ew" edges="De2D D2C C2Cw"/>
    <route id="r_col0_sn" edges="As2A A2C C2Cn"/>
    <route id="r_col0_ns" edges="Cn2C C2A A2As"/>
    <route id="r_col1_sn" edges="Bs2B B2D D2Dn"/>
    <route id="r_col1_ns" edges="Dn2D D2B B2Bs"/>
    <route id="r_turn_a" edges="Aw2A A2C C2D D2De"/>
    <route id="r_turn_b" edges="Dn2D D2B B2A A2As"/>
    <route id="r_turn_c" edges="Bs2B B2D D2C C2Cw"/>
    <route id="r_turn_d" edges="Cn2C C2D D2B B2Be"/>
    <flow id="row0_we" type="car" route="r_row0_we" begin="0" end="3600" vehsPerHour="300" departLane="best" departSpeed="max"/>
    <flow id="row0_ew" type="car" route="r_row0_ew" begin="0" end="3600" vehsPerHour="300" departLane="best" departSpeed="max"/>
    <flow id="row1_we" type="car" route="r_row1_we" begin="0" end="3600" vehsPerHour="300" departLane="best" departSpeed="max"/>
    <flow id="row1_ew" type="car" route="r_row1_ew" begin="0" end="3600" vehsPerHour="300" departLane="best" departSpeed="max"/>
    <flow id="col0_sn" type="car" route="r_col0_sn" begin="0" end="3600" vehsPerHour="200" departLane="best" departSpeed="max"/>
    <flow id="col0_ns" type="car" route="r_col0_ns" begin="0" end="3600" vehsPerHour="200" departLane="best" departSpeed="max"/>
    <flow id="col1_sn" type="car" route="r_col1_sn" begin="0" end="3600" vehsPerHour="200" departLane="best" departSpeed="max"/>
    <flow id="col1_ns" type="car" route="r_col1_ns" begin="0" end="3600" vehsPerHour="200" departLane="best" departSpeed="max"/>
    <flow id="turn_a" type="car" route="r_turn_a" begin="0" end="3600" vehsPerHour="60" departLane="best" departSpeed="max"/>
    <flow id="turn_b" type="car" route="r_turn_b" begin="0" end="3600" vehsPerHour="60" departLane="best" departSpeed="max"/>
    <flow id="turn_c" type="car" route="r_turn_c" begin="0" end="3600" vehsPerHour="60" departLane="best" departSpeed="max"/>
    <flow id="turn_d" type="car" route="r_turn_d" begin="0" end="3600" vehsPerHour="60" departLane="best" departSpeed="max"/>
</routes>
