<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T20:15:19.894403+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="city.nod.xml"/>
        <edge-files value="city.edg.xml"/>
        <connection-files value="city.con.xml"/>
    </input>

    <output>
        <output-file value="city.tls-static.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <tls_building>
        <tls.set value="A1,B1,C1,D1,A2,B2,C2,D2,A3,B3,C3,D3,A4,B4,C4,D4"/>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <xml-validation value="never"/>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-200.00,-200.00,800.00,800.00" origBoundary="-200.00,-200.00,800.00,800.00" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="-1.60,7.20 -1.95,4.75 -3.00,3.00 -4.75,1.95 -7.20,1.60"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="14.40" shape="-1.60,7.20 -1.60,-7.20"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="8.00" length="4.07" shape="-1.60,7.20 -1.05,3.35 -0.96,3.20"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="8.00" length="10.13" shape="-0.96,3.20 0.60,0.60 3.35,-1.05 7.20,-1.60"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.51" length="9.03" shape="7.20,1.60 4.75,1.95 3.00,3.00 1.95,4.75 1.60,7.20"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="13.89" length="14.40" shape="7.20,1.60 -7.20,1.60"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="8.00" length="4.07" shape="7.20,1.60 3.35,1.05 3.20,0.96"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="8.00" length="10.13" shape="3.20,0.96 0.60,-0.60 -1.05,-3.35 -1.60,-7.20"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="6.51" length="9.03" shape="1.60,-7.20 1.95,-4.75 3.00,-3.00 4.75,-1.95 7.20,-1.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="13.89" length="14.40" shape="1.60,-7.20 1.60,7.20"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="8.00" length="4.07" shape="1.60,-7.20 1.05,-3.35 0.96,-3.20"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="8.00" length="10.13" shape="0.96,-3.20 -0.60,-0.60 -3.35,1.05 -7.20,1.60"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="6.51" length="9.03" shape="-7.20,-1.60 -4.75,-1.95 -3.00,-3.00 -1.95,-4.75 -1.60,-7.20"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="13.89" length="14.40" shape="-7.20,-1.60 7.20,-1.60"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="8.00" length="4.07" shape="-7.20,-1.60 -3.35,-1.05 -3.20,-0.96"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="8.00" length="10.13" shape="-3.20,-0.96 -0.60,0.60 1.05,3.35 1.60,7.20"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.51" length="9.03" shape="-1.60,210.40 -1.95,207.95 -3.00,206.20 -4.75,205.15 -7.20,204.80"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="13.89" length="20.80" shape="-1.60,210.40 -1.60,189.60"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="8.67" length="5.56" shape="-1.60,210.40 -1.05,205.15 -0.94,204.89"/>
    </edge>
    <edge id=":A2_14" function="internal">
        <lane id=":A2_14_0" index="0" speed="8.67" length="11.29" shape="-0.94,204.89 0.60,201.40 3.35,199.15 7.20,198.40"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="6.51" length="9.03" shape="7.20,204.80 4.75,205.15 3.00,206.20 1.95,207.95 1.60,210.40"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="13.89" length="14.40" shape="7.20,204.80 -7.20,204.80"/>
        <lane id=":A2_4_1" index="1" speed="13.89" length="14.40" shape="7.20,201.60 -7.20,201.60"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="8.67" length="3.71" shape="7.20,201.60 3.56,200.89"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" speed="8.67" length="13.14" shape="3.56,200.89 3.35,200.85 0.60,198.60 -1.05,194.85 -1.60,189.60"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="6.51" length="9.03" shape="1.60,189.60 1.95,192.05 3.00,193.80 4.75,194.85 7.20,195.20"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="13.89" length="20.80" shape="1.60,189.60 1.60,210.40"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="8.67" length="5.56" shape="1.60,189.60 1.05,194.85 0.94,195.11"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" speed="8.67" length="11.29" shape="0.94,195.11 -0.60,198.60 -3.35,200.85 -7.20,201.60"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" speed="6.51" length="9.03" shape="-7.20,195.20 -4.75,194.85 -3.00,193.80 -1.95,192.05 -1.60,189.60"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="13.89" length="14.40" shape="-7.20,195.20 7.20,195.20"/>
        <lane id=":A2_11_1" index="1" speed="13.89" length="14.40" shape="-7.20,198.40 7.20,198.40"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="8.67" length="3.71" shape="-7.20,198.40 -3.56,199.11"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" speed="8.67" length="13.14" shape="-3.56,199.11 -3.35,199.15 -0.60,201.40 1.05,205.15 1.60,210.40"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="6.51" length="9.03" shape="-1.60,410.40 -1.95,407.95 -3.00,406.20 -4.75,405.15 -7.20,404.80"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" speed="13.89" length="20.80" shape="-1.60,410.40 -1.60,389.60"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="8.67" length="5.56" shape="-1.60,410.40 -1.05,405.15 -0.94,404.89"/>
    </edge>
    <edge id=":A3_14" function="internal">
        <lane id=":A3_14_0" index="0" speed="8.67" length="11.29" shape="-0.94,404.89 0.60,401.40 3.35,399.15 7.20,398.40"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="6.51" length="9.03" shape="7.20,404.80 4.75,405.15 3.00,406.20 1.95,407.95 1.60,410.40"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="13.89" length="14.40" shape="7.20,404.80 -7.20,404.80"/>
        <lane id=":A3_4_1" index="1" speed="13.89" length="14.40" shape="7.20,401.60 -7.20,401.60"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="8.67" length="3.71" shape="7.20,401.60 3.56,400.89"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" speed="8.67" length="13.14" shape="3.56,400.89 3.35,400.85 0.60,398.60 -1.05,394.85 -1.60,389.60"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" speed="6.51" length="9.03" shape="1.60,389.60 1.95,392.05 3.00,393.80 4.75,394.85 7.20,395.20"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" speed="13.89" length="20.80" shape="1.60,389.60 1.60,410.40"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" speed="8.67" length="5.56" shape="1.60,389.60 1.05,394.85 0.94,395.11"/>
    </edge>
    <edge id=":A3_16" function="internal">
        <lane id=":A3_16_0" index="0" speed="8.67" length="11.29" shape="0.94,395.11 -0.60,398.60 -3.35,400.85 -7.20,401.60"/>
    </edge>
    <edge id=":A3_10" function="internal">
        <lane id=":A3_10_0" index="0" speed="6.51" length="9.03" shape="-7.20,395.20 -4.75,394.85 -3.00,393.80 -1.95,392.05 -1.60,389.60"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" speed="13.89" length="14.40" shape="-7.20,395.20 7.20,395.20"/>
        <lane id=":A3_11_1" index="1" speed="13.89" length="14.40" shape="-7.20,398.40 7.20,398.40"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" speed="8.67" length="3.71" shape="-7.20,398.40 -3.56,399.11"/>
    </edge>
    <edge id=":A3_17" function="internal">
        <lane id=":A3_17_0" index="0" speed="8.67" length="13.14" shape="-3.56,399.11 -3.35,399.15 -0.60,401.40 1.05,405.15 1.60,410.40"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="6.51" length="9.03" shape="-1.60,607.20 -1.95,604.75 -3.00,603.00 -4.75,601.95 -7.20,601.60"/>
    </edge>
    <edge id=":A4_1" function="internal">
        <lane id=":A4_1_0" index="0" speed="13.89" length="14.40" shape="-1.60,607.20 -1.60,592.80"/>
    </edge>
    <edge id=":A4_2" function="internal">
        <lane id=":A4_2_0" index="0" speed="8.00" length="4.07" shape="-1.60,607.20 -1.05,603.35 -0.96,603.20"/>
    </edge>
    <edge id=":A4_12" function="internal">
        <lane id=":A4_12_0" index="0" speed="8.00" length="10.13" shape="-0.96,603.20 0.60,600.60 3.35,598.95 7.20,598.40"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" speed="6.51" length="9.03" shape="7.20,601.60 4.75,601.95 3.00,603.00 1.95,604.75 1.60,607.20"/>
    </edge>
    <edge id=":A4_4" function="internal">
        <lane id=":A4_4_0" index="0" speed="13.89" length="14.40" shape="7.20,601.60 -7.20,601.60"/>
    </edge>
    <edge id=":A4_5" function="internal">
        <lane id=":A4_5_0" index="0" speed="8.00" length="4.07" shape="7.20,601.60 3.35,601.05 3.20,600.96"/>
    </edge>
    <edge id=":A4_13" function="internal">
        <lane id=":A4_13_0" index="0" speed="8.00" length="10.13" shape="3.20,600.96 0.60,599.40 -1.05,596.65 -1.60,592.80"/>
    </edge>
    <edge id=":A4_6" function="internal">
        <lane id=":A4_6_0" index="0" speed="6.51" length="9.03" shape="1.60,592.80 1.95,595.25 3.00,597.00 4.75,598.05 7.20,598.40"/>
    </edge>
    <edge id=":A4_7" function="internal">
        <lane id=":A4_7_0" index="0" speed="13.89" length="14.40" shape="1.60,592.80 1.60,607.20"/>
    </edge>
    <edge id=":A4_8" function="internal">
        <lane id=":A4_8_0" index="0" speed="8.00" length="4.07" shape="1.60,592.80 1.05,596.65 0.96,596.80"/>
    </edge>
    <edge id=":A4_14" function="internal">
        <lane id=":A4_14_0" index="0" speed="8.00" length="10.13" shape="0.96,596.80 -0.60,599.40 -3.35,601.05 -7.20,601.60"/>
    </edge>
    <edge id=":A4_9" function="internal">
        <lane id=":A4_9_0" index="0" speed="6.51" length="9.03" shape="-7.20,598.40 -4.75,598.05 -3.00,597.00 -1.95,595.25 -1.60,592.80"/>
    </edge>
    <edge id=":A4_10" function="internal">
        <lane id=":A4_10_0" index="0" speed="13.89" length="14.40" shape="-7.20,598.40 7.20,598.40"/>
    </edge>
    <edge id=":A4_11" function="internal">
        <lane id=":A4_11_0" index="0" speed="8.00" length="4.07" shape="-7.20,598.40 -3.35,598.95 -3.20,599.04"/>
    </edge>
    <edge id=":A4_15" function="internal">
        <lane id=":A4_15_0" index="0" speed="8.00" length="10.13" shape="-3.20,599.04 -0.60,600.60 1.05,603.35 1.60,607.20"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="195.20,7.20 194.85,4.75 193.80,3.00 192.05,1.95 189.60,1.60"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="14.40" shape="195.20,7.20 195.20,-7.20"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="14.40" shape="198.40,7.20 198.40,-7.20"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="8.67" length="3.71" shape="198.40,7.20 199.11,3.56"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="8.67" length="13.14" shape="199.11,3.56 199.15,3.35 201.40,0.60 205.15,-1.05 210.40,-1.60"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.51" length="9.03" shape="210.40,1.60 207.95,1.95 206.20,3.00 205.15,4.75 204.80,7.20"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="20.80" shape="210.40,1.60 189.60,1.60"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="8.67" length="5.56" shape="210.40,1.60 205.15,1.05 204.89,0.94"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="8.67" length="11.29" shape="204.89,0.94 201.40,-0.60 199.15,-3.35 198.40,-7.20"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="6.51" length="9.03" shape="204.80,-7.20 205.15,-4.75 206.20,-3.00 207.95,-1.95 210.40,-1.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="13.89" length="14.40" shape="204.80,-7.20 204.80,7.20"/>
        <lane id=":B1_8_1" index="1" speed="13.89" length="14.40" shape="201.60,-7.20 201.60,7.20"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="8.67" length="3.71" shape="201.60,-7.20 200.89,-3.56"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="8.67" length="13.14" shape="200.89,-3.56 200.85,-3.35 198.60,-0.60 194.85,1.05 189.60,1.60"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="6.51" length="9.03" shape="189.60,-1.60 192.05,-1.95 193.80,-3.00 194.85,-4.75 195.20,-7.20"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="13.89" length="20.80" shape="189.60,-1.60 210.40,-1.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="8.67" length="5.56" shape="189.60,-1.60 194.85,-1.05 195.11,-0.94"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="8.67" length="11.29" shape="195.11,-0.94 198.60,0.60 200.85,3.35 201.60,7.20"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="195.20,210.40 194.85,207.95 193.80,206.20 192.05,205.15 189.60,204.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="20.80" shape="195.20,210.40 195.20,189.60"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="20.80" shape="198.40,210.40 198.40,189.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.26" length="5.01" shape="198.40,210.40 199.11,205.44"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="9.26" length="14.34" shape="199.11,205.44 199.15,205.15 201.40,201.40 205.15,199.15 210.40,198.40"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="6.51" length="9.03" shape="210.40,204.80 207.95,205.15 206.20,206.20 205.15,207.95 204.80,210.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.89" length="20.80" shape="210.40,204.80 189.60,204.80"/>
        <lane id=":B2_5_1" index="1" speed="13.89" length="20.80" shape="210.40,201.60 189.60,201.60"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="9.26" length="5.01" shape="210.40,201.60 205.44,200.89"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="9.26" length="14.34" shape="205.44,200.89 205.15,200.85 201.40,198.60 199.15,194.85 198.40,189.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="6.51" length="9.03" shape="204.80,189.60 205.15,192.05 206.20,193.80 207.95,194.85 210.40,195.20"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.89" length="20.80" shape="204.80,189.60 204.80,210.40"/>
        <lane id=":B2_9_1" index="1" speed="13.89" length="20.80" shape="201.60,189.60 201.60,210.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="9.26" length="5.01" shape="201.60,189.60 200.89,194.56"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="9.26" length="14.34" shape="200.89,194.56 200.85,194.85 198.60,198.60 194.85,200.85 189.60,201.60"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="6.51" length="9.03" shape="189.60,195.20 192.05,194.85 193.80,193.80 194.85,192.05 195.20,189.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="13.89" length="20.80" shape="189.60,195.20 210.40,195.20"/>
        <lane id=":B2_13_1" index="1" speed="13.89" length="20.80" shape="189.60,198.40 210.40,198.40"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="9.26" length="5.01" shape="189.60,198.40 194.56,199.11"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="9.26" length="14.34" shape="194.56,199.11 194.85,199.15 198.60,201.40 200.85,205.15 201.60,210.40"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" shape="195.20,410.40 194.85,407.95 193.80,406.20 192.05,405.15 189.60,404.80"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="20.80" shape="195.20,410.40 195.20,389.60"/>
        <lane id=":B3_1_1" index="1" speed="13.89" length="20.80" shape="198.40,410.40 198.40,389.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="9.26" length="5.01" shape="198.40,410.40 199.11,405.44"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="9.26" length="14.34" shape="199.11,405.44 199.15,405.15 201.40,401.40 205.15,399.15 210.40,398.40"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="6.51" length="9.03" shape="210.40,404.80 207.95,405.15 206.20,406.20 205.15,407.95 204.80,410.40"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="13.89" length="20.80" shape="210.40,404.80 189.60,404.80"/>
        <lane id=":B3_5_1" index="1" speed="13.89" length="20.80" shape="210.40,401.60 189.60,401.60"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="9.26" length="5.01" shape="210.40,401.60 205.44,400.89"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="9.26" length="14.34" shape="205.44,400.89 205.15,400.85 201.40,398.60 199.15,394.85 198.40,389.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="6.51" length="9.03" shape="204.80,389.60 205.15,392.05 206.20,393.80 207.95,394.85 210.40,395.20"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="13.89" length="20.80" shape="204.80,389.60 204.80,410.40"/>
        <lane id=":B3_9_1" index="1" speed="13.89" length="20.80" shape="201.60,389.60 201.60,410.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="9.26" length="5.01" shape="201.60,389.60 200.89,394.56"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" speed="9.26" length="14.34" shape="200.89,394.56 200.85,394.85 198.60,398.60 194.85,400.85 189.60,401.60"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="6.51" length="9.03" shape="189.60,395.20 192.05,394.85 193.80,393.80 194.85,392.05 195.20,389.60"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="13.89" length="20.80" shape="189.60,395.20 210.40,395.20"/>
        <lane id=":B3_13_1" index="1" speed="13.89" length="20.80" shape="189.60,398.40 210.40,398.40"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="9.26" length="5.01" shape="189.60,398.40 194.56,399.11"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" speed="9.26" length="14.34" shape="194.56,399.11 194.85,399.15 198.60,401.40 200.85,405.15 201.60,410.40"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.51" length="9.03" shape="195.20,607.20 194.85,604.75 193.80,603.00 192.05,601.95 189.60,601.60"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.89" length="14.40" shape="195.20,607.20 195.20,592.80"/>
        <lane id=":B4_1_1" index="1" speed="13.89" length="14.40" shape="198.40,607.20 198.40,592.80"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="8.67" length="3.71" shape="198.40,607.20 199.11,603.56"/>
    </edge>
    <edge id=":B4_14" function="internal">
        <lane id=":B4_14_0" index="0" speed="8.67" length="13.14" shape="199.11,603.56 199.15,603.35 201.40,600.60 205.15,598.95 210.40,598.40"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="6.51" length="9.03" shape="210.40,601.60 207.95,601.95 206.20,603.00 205.15,604.75 204.80,607.20"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="13.89" length="20.80" shape="210.40,601.60 189.60,601.60"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="8.67" length="5.56" shape="210.40,601.60 205.15,601.05 204.89,600.94"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="8.67" length="11.29" shape="204.89,600.94 201.40,599.40 199.15,596.65 198.40,592.80"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="6.51" length="9.03" shape="204.80,592.80 205.15,595.25 206.20,597.00 207.95,598.05 210.40,598.40"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="13.89" length="14.40" shape="204.80,592.80 204.80,607.20"/>
        <lane id=":B4_8_1" index="1" speed="13.89" length="14.40" shape="201.60,592.80 201.60,607.20"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="8.67" length="3.71" shape="201.60,592.80 200.89,596.44"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="8.67" length="13.14" shape="200.89,596.44 200.85,596.65 198.60,599.40 194.85,601.05 189.60,601.60"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="6.51" length="9.03" shape="189.60,598.40 192.05,598.05 193.80,597.00 194.85,595.25 195.20,592.80"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="13.89" length="20.80" shape="189.60,598.40 210.40,598.40"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="8.67" length="5.56" shape="189.60,598.40 194.85,598.95 195.11,599.06"/>
    </edge>
    <edge id=":B4_17" function="internal">
        <lane id=":B4_17_0" index="0" speed="8.67" length="11.29" shape="195.11,599.06 198.60,600.60 200.85,603.35 201.60,607.20"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="395.20,7.20 394.85,4.75 393.80,3.00 392.05,1.95 389.60,1.60"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="14.40" shape="395.20,7.20 395.20,-7.20"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="14.40" shape="398.40,7.20 398.40,-7.20"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="8.67" length="3.71" shape="398.40,7.20 399.11,3.56"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="8.67" length="13.14" shape="399.11,3.56 399.15,3.35 401.40,0.60 405.15,-1.05 410.40,-1.60"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="6.51" length="9.03" shape="410.40,1.60 407.95,1.95 406.20,3.00 405.15,4.75 404.80,7.20"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.89" length="20.80" shape="410.40,1.60 389.60,1.60"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="8.67" length="5.56" shape="410.40,1.60 405.15,1.05 404.89,0.94"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="8.67" length="11.29" shape="404.89,0.94 401.40,-0.60 399.15,-3.35 398.40,-7.20"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="6.51" length="9.03" shape="404.80,-7.20 405.15,-4.75 406.20,-3.00 407.95,-1.95 410.40,-1.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="13.89" length="14.40" shape="404.80,-7.20 404.80,7.20"/>
        <lane id=":C1_8_1" index="1" speed="13.89" length="14.40" shape="401.60,-7.20 401.60,7.20"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="8.67" length="3.71" shape="401.60,-7.20 400.89,-3.56"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="8.67" length="13.14" shape="400.89,-3.56 400.85,-3.35 398.60,-0.60 394.85,1.05 389.60,1.60"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="6.51" length="9.03" shape="389.60,-1.60 392.05,-1.95 393.80,-3.00 394.85,-4.75 395.20,-7.20"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="13.89" length="20.80" shape="389.60,-1.60 410.40,-1.60"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="8.67" length="5.56" shape="389.60,-1.60 394.85,-1.05 395.11,-0.94"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="8.67" length="11.29" shape="395.11,-0.94 398.60,0.60 400.85,3.35 401.60,7.20"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="395.20,210.40 394.85,207.95 393.80,206.20 392.05,205.15 389.60,204.80"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="20.80" shape="395.20,210.40 395.20,189.60"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="20.80" shape="398.40,210.40 398.40,189.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="9.26" length="5.01" shape="398.40,210.40 399.11,205.44"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="9.26" length="14.34" shape="399.11,205.44 399.15,205.15 401.40,201.40 405.15,199.15 410.40,198.40"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="6.51" length="9.03" shape="410.40,204.80 407.95,205.15 406.20,206.20 405.15,207.95 404.80,210.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="13.89" length="20.80" shape="410.40,204.80 389.60,204.80"/>
        <lane id=":C2_5_1" index="1" speed="13.89" length="20.80" shape="410.40,201.60 389.60,201.60"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="9.26" length="5.01" shape="410.40,201.60 405.44,200.89"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="9.26" length="14.34" shape="405.44,200.89 405.15,200.85 401.40,198.60 399.15,194.85 398.40,189.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="6.51" length="9.03" shape="404.80,189.60 405.15,192.05 406.20,193.80 407.95,194.85 410.40,195.20"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="13.89" length="20.80" shape="404.80,189.60 404.80,210.40"/>
        <lane id=":C2_9_1" index="1" speed="13.89" length="20.80" shape="401.60,189.60 401.60,210.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="9.26" length="5.01" shape="401.60,189.60 400.89,194.56"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="9.26" length="14.34" shape="400.89,194.56 400.85,194.85 398.60,198.60 394.85,200.85 389.60,201.60"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="6.51" length="9.03" shape="389.60,195.20 392.05,194.85 393.80,193.80 394.85,192.05 395.20,189.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="13.89" length="20.80" shape="389.60,195.20 410.40,195.20"/>
        <lane id=":C2_13_1" index="1" speed="13.89" length="20.80" shape="389.60,198.40 410.40,198.40"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="9.26" length="5.01" shape="389.60,198.40 394.56,199.11"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="9.26" length="14.34" shape="394.56,199.11 394.85,199.15 398.60,201.40 400.85,205.15 401.60,210.40"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" shape="395.20,410.40 394.85,407.95 393.80,406.20 392.05,405.15 389.60,404.80"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="20.80" shape="395.20,410.40 395.20,389.60"/>
        <lane id=":C3_1_1" index="1" speed="13.89" length="20.80" shape="398.40,410.40 398.40,389.60"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="9.26" length="5.01" shape="398.40,410.40 399.11,405.44"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="9.26" length="14.34" shape="399.11,405.44 399.15,405.15 401.40,401.40 405.15,399.15 410.40,398.40"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="6.51" length="9.03" shape="410.40,404.80 407.95,405.15 406.20,406.20 405.15,407.95 404.80,410.40"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="13.89" length="20.80" shape="410.40,404.80 389.60,404.80"/>
        <lane id=":C3_5_1" index="1" speed="13.89" length="20.80" shape="410.40,401.60 389.60,401.60"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="9.26" length="5.01" shape="410.40,401.60 405.44,400.89"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="9.26" length="14.34" shape="405.44,400.89 405.15,400.85 401.40,398.60 399.15,394.85 398.40,389.60"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="6.51" length="9.03" shape="404.80,389.60 405.15,392.05 406.20,393.80 407.95,394.85 410.40,395.20"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="13.89" length="20.80" shape="404.80,389.60 404.80,410.40"/>
        <lane id=":C3_9_1" index="1" speed="13.89" length="20.80" shape="401.60,389.60 401.60,410.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="9.26" length="5.01" shape="401.60,389.60 400.89,394.56"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="9.26" length="14.34" shape="400.89,394.56 400.85,394.85 398.60,398.60 394.85,400.85 389.60,401.60"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="6.51" length="9.03" shape="389.60,395.20 392.05,394.85 393.80,393.80 394.85,392.05 395.20,389.60"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="13.89" length="20.80" shape="389.60,395.20 410.40,395.20"/>
        <lane id=":C3_13_1" index="1" speed="13.89" length="20.80" shape="389.60,398.40 410.40,398.40"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="9.26" length="5.01" shape="389.60,398.40 394.56,399.11"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" speed="9.26" length="14.34" shape="394.56,399.11 394.85,399.15 398.60,401.40 400.85,405.15 401.60,410.40"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="6.51" length="9.03" shape="395.20,607.20 394.85,604.75 393.80,603.00 392.05,601.95 389.60,601.60"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.89" length="14.40" shape="395.20,607.20 395.20,592.80"/>
        <lane id=":C4_1_1" index="1" speed="13.89" length="14.40" shape="398.40,607.20 398.40,592.80"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="8.67" length="3.71" shape="398.40,607.20 399.11,603.56"/>
    </edge>
    <edge id=":C4_14" function="internal">
        <lane id=":C4_14_0" index="0" speed="8.67" length="13.14" shape="399.11,603.56 399.15,603.35 401.40,600.60 405.15,598.95 410.40,598.40"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="6.51" length="9.03" shape="410.40,601.60 407.95,601.95 406.20,603.00 405.15,604.75 404.80,607.20"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="13.89" length="20.80" shape="410.40,601.60 389.60,601.60"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="8.67" length="5.56" shape="410.40,601.60 405.15,601.05 404.89,600.94"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="8.67" length="11.29" shape="404.89,600.94 401.40,599.40 399.15,596.65 398.40,592.80"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="6.51" length="9.03" shape="404.80,592.80 405.15,595.25 406.20,597.00 407.95,598.05 410.40,598.40"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="13.89" length="14.40" shape="404.80,592.80 404.80,607.20"/>
        <lane id=":C4_8_1" index="1" speed="13.89" length="14.40" shape="401.60,592.80 401.60,607.20"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="8.67" length="3.71" shape="401.60,592.80 400.89,596.44"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" speed="8.67" length="13.14" shape="400.89,596.44 400.85,596.65 398.60,599.40 394.85,601.05 389.60,601.60"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="6.51" length="9.03" shape="389.60,598.40 392.05,598.05 393.80,597.00 394.85,595.25 395.20,592.80"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="13.89" length="20.80" shape="389.60,598.40 410.40,598.40"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="8.67" length="5.56" shape="389.60,598.40 394.85,598.95 395.11,599.06"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" speed="8.67" length="11.29" shape="395.11,599.06 398.60,600.60 400.85,603.35 401.60,607.20"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="598.40,7.20 598.05,4.75 597.00,3.00 595.25,1.95 592.80,1.60"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="14.40" shape="598.40,7.20 598.40,-7.20"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="8.00" length="4.07" shape="598.40,7.20 598.95,3.35 599.04,3.20"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="8.00" length="10.13" shape="599.04,3.20 600.60,0.60 603.35,-1.05 607.20,-1.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="6.51" length="9.03" shape="607.20,1.60 604.75,1.95 603.00,3.00 601.95,4.75 601.60,7.20"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="13.89" length="14.40" shape="607.20,1.60 592.80,1.60"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="8.00" length="4.07" shape="607.20,1.60 603.35,1.05 603.20,0.96"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="8.00" length="10.13" shape="603.20,0.96 600.60,-0.60 598.95,-3.35 598.40,-7.20"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="6.51" length="9.03" shape="601.60,-7.20 601.95,-4.75 603.00,-3.00 604.75,-1.95 607.20,-1.60"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="13.89" length="14.40" shape="601.60,-7.20 601.60,7.20"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="8.00" length="4.07" shape="601.60,-7.20 601.05,-3.35 600.96,-3.20"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" speed="8.00" length="10.13" shape="600.96,-3.20 599.40,-0.60 596.65,1.05 592.80,1.60"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="6.51" length="9.03" shape="592.80,-1.60 595.25,-1.95 597.00,-3.00 598.05,-4.75 598.40,-7.20"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="13.89" length="14.40" shape="592.80,-1.60 607.20,-1.60"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="8.00" length="4.07" shape="592.80,-1.60 596.65,-1.05 596.80,-0.96"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="8.00" length="10.13" shape="596.80,-0.96 599.40,0.60 601.05,3.35 601.60,7.20"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="598.40,210.40 598.05,207.95 597.00,206.20 595.25,205.15 592.80,204.80"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="20.80" shape="598.40,210.40 598.40,189.60"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="8.67" length="5.56" shape="598.40,210.40 598.95,205.15 599.06,204.89"/>
    </edge>
    <edge id=":D2_14" function="internal">
        <lane id=":D2_14_0" index="0" speed="8.67" length="11.29" shape="599.06,204.89 600.60,201.40 603.35,199.15 607.20,198.40"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="6.51" length="9.03" shape="607.20,204.80 604.75,205.15 603.00,206.20 601.95,207.95 601.60,210.40"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="13.89" length="14.40" shape="607.20,204.80 592.80,204.80"/>
        <lane id=":D2_4_1" index="1" speed="13.89" length="14.40" shape="607.20,201.60 592.80,201.60"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="8.67" length="3.71" shape="607.20,201.60 603.56,200.89"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="8.67" length="13.14" shape="603.56,200.89 603.35,200.85 600.60,198.60 598.95,194.85 598.40,189.60"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="6.51" length="9.03" shape="601.60,189.60 601.95,192.05 603.00,193.80 604.75,194.85 607.20,195.20"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="13.89" length="20.80" shape="601.60,189.60 601.60,210.40"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="8.67" length="5.56" shape="601.60,189.60 601.05,194.85 600.94,195.11"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" speed="8.67" length="11.29" shape="600.94,195.11 599.40,198.60 596.65,200.85 592.80,201.60"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="6.51" length="9.03" shape="592.80,195.20 595.25,194.85 597.00,193.80 598.05,192.05 598.40,189.60"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="13.89" length="14.40" shape="592.80,195.20 607.20,195.20"/>
        <lane id=":D2_11_1" index="1" speed="13.89" length="14.40" shape="592.80,198.40 607.20,198.40"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="8.67" length="3.71" shape="592.80,198.40 596.44,199.11"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" speed="8.67" length="13.14" shape="596.44,199.11 596.65,199.15 599.40,201.40 601.05,205.15 601.60,210.40"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" shape="598.40,410.40 598.05,407.95 597.00,406.20 595.25,405.15 592.80,404.80"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="20.80" shape="598.40,410.40 598.40,389.60"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="8.67" length="5.56" shape="598.40,410.40 598.95,405.15 599.06,404.89"/>
    </edge>
    <edge id=":D3_14" function="internal">
        <lane id=":D3_14_0" index="0" speed="8.67" length="11.29" shape="599.06,404.89 600.60,401.40 603.35,399.15 607.20,398.40"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="6.51" length="9.03" shape="607.20,404.80 604.75,405.15 603.00,406.20 601.95,407.95 601.60,410.40"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="13.89" length="14.40" shape="607.20,404.80 592.80,404.80"/>
        <lane id=":D3_4_1" index="1" speed="13.89" length="14.40" shape="607.20,401.60 592.80,401.60"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="8.67" length="3.71" shape="607.20,401.60 603.56,400.89"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="8.67" length="13.14" shape="603.56,400.89 603.35,400.85 600.60,398.60 598.95,394.85 598.40,389.60"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="6.51" length="9.03" shape="601.60,389.60 601.95,392.05 603.00,393.80 604.75,394.85 607.20,395.20"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="13.89" length="20.80" shape="601.60,389.60 601.60,410.40"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="8.67" length="5.56" shape="601.60,389.60 601.05,394.85 600.94,395.11"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" speed="8.67" length="11.29" shape="600.94,395.11 599.40,398.60 596.65,400.85 592.80,401.60"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" speed="6.51" length="9.03" shape="592.80,395.20 595.25,394.85 597.00,393.80 598.05,392.05 598.40,389.60"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="13.89" length="14.40" shape="592.80,395.20 607.20,395.20"/>
        <lane id=":D3_11_1" index="1" speed="13.89" length="14.40" shape="592.80,398.40 607.20,398.40"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="8.67" length="3.71" shape="592.80,398.40 596.44,399.11"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" speed="8.67" length="13.14" shape="596.44,399.11 596.65,399.15 599.40,401.40 601.05,405.15 601.60,410.40"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="6.51" length="9.03" shape="598.40,607.20 598.05,604.75 597.00,603.00 595.25,601.95 592.80,601.60"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="14.40" shape="598.40,607.20 598.40,592.80"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" speed="8.00" length="4.07" shape="598.40,607.20 598.95,603.35 599.04,603.20"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" speed="8.00" length="10.13" shape="599.04,603.20 600.60,600.60 603.35,598.95 607.20,598.40"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="6.51" length="9.03" shape="607.20,601.60 604.75,601.95 603.00,603.00 601.95,604.75 601.60,607.20"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="13.89" length="14.40" shape="607.20,601.60 592.80,601.60"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="8.00" length="4.07" shape="607.20,601.60 603.35,601.05 603.20,600.96"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" speed="8.00" length="10.13" shape="603.20,600.96 600.60,599.40 598.95,596.65 598.40,592.80"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" speed="6.51" length="9.03" shape="601.60,592.80 601.95,595.25 603.00,597.00 604.75,598.05 607.20,598.40"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="13.89" length="14.40" shape="601.60,592.80 601.60,607.20"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="8.00" length="4.07" shape="601.60,592.80 601.05,596.65 600.96,596.80"/>
    </edge>
    <edge id=":D4_14" function="internal">
        <lane id=":D4_14_0" index="0" speed="8.00" length="10.13" shape="600.96,596.80 599.40,599.40 596.65,601.05 592.80,601.60"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="6.51" length="9.03" shape="592.80,598.40 595.25,598.05 597.00,597.00 598.05,595.25 598.40,592.80"/>
    </edge>
    <edge id=":D4_10" function="internal">
        <lane id=":D4_10_0" index="0" speed="13.89" length="14.40" shape="592.80,598.40 607.20,598.40"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="8.00" length="4.07" shape="592.80,598.40 596.65,598.95 596.80,599.04"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" speed="8.00" length="10.13" shape="596.80,599.04 599.40,600.60 601.05,603.35 601.60,607.20"/>
    </edge>

    <edge id="A1-A1s" from="A1" to="A1s" priority="1">
        <lane id="A1-A1s_0" index="0" speed="13.89" length="192.80" shape="-1.60,-7.20 -1.60,-200.00"/>
    </edge>
    <edge id="A1-A1w" from="A1" to="A1w" priority="2">
        <lane id="A1-A1w_0" index="0" speed="13.89" length="192.80" shape="-7.20,1.60 -200.00,1.60"/>
    </edge>
    <edge id="A1-A2" from="A1" to="A2" priority="1">
        <lane id="A1-A2_0" index="0" speed="13.89" length="182.40" shape="1.60,7.20 1.60,189.60"/>
    </edge>
    <edge id="A1-B1" from="A1" to="B1" priority="2">
        <lane id="A1-B1_0" index="0" speed="13.89" length="182.40" shape="7.20,-1.60 189.60,-1.60"/>
    </edge>
    <edge id="A1s-A1" from="A1s" to="A1" priority="1">
        <lane id="A1s-A1_0" index="0" speed="13.89" length="192.80" shape="1.60,-200.00 1.60,-7.20"/>
    </edge>
    <edge id="A1w-A1" from="A1w" to="A1" priority="2">
        <lane id="A1w-A1_0" index="0" speed="13.89" length="192.80" shape="-200.00,-1.60 -7.20,-1.60"/>
    </edge>
    <edge id="A2-A1" from="A2" to="A1" priority="1">
        <lane id="A2-A1_0" index="0" speed="13.89" length="182.40" shape="-1.60,189.60 -1.60,7.20"/>
    </edge>
    <edge id="A2-A2w" from="A2" to="A2w" priority="4">
        <lane id="A2-A2w_0" index="0" speed="13.89" length="192.80" shape="-7.20,204.80 -200.00,204.80"/>
        <lane id="A2-A2w_1" index="1" speed="13.89" length="192.80" shape="-7.20,201.60 -200.00,201.60"/>
    </edge>
    <edge id="A2-A3" from="A2" to="A3" priority="1">
        <lane id="A2-A3_0" index="0" speed="13.89" length="179.20" shape="1.60,210.40 1.60,389.60"/>
    </edge>
    <edge id="A2-B2" from="A2" to="B2" priority="4">
        <lane id="A2-B2_0" index="0" speed="13.89" length="182.40" shape="7.20,195.20 189.60,195.20"/>
        <lane id="A2-B2_1" index="1" speed="13.89" length="182.40" shape="7.20,198.40 189.60,198.40"/>
    </edge>
    <edge id="A2w-A2" from="A2w" to="A2" priority="4">
        <lane id="A2w-A2_0" index="0" speed="13.89" length="192.80" shape="-200.00,195.20 -7.20,195.20"/>
        <lane id="A2w-A2_1" index="1" speed="13.89" length="192.80" shape="-200.00,198.40 -7.20,198.40"/>
    </edge>
    <edge id="A3-A2" from="A3" to="A2" priority="1">
        <lane id="A3-A2_0" index="0" speed="13.89" length="179.20" shape="-1.60,389.60 -1.60,210.40"/>
    </edge>
    <edge id="A3-A3w" from="A3" to="A3w" priority="4">
        <lane id="A3-A3w_0" index="0" speed="13.89" length="192.80" shape="-7.20,404.80 -200.00,404.80"/>
        <lane id="A3-A3w_1" index="1" speed="13.89" length="192.80" shape="-7.20,401.60 -200.00,401.60"/>
    </edge>
    <edge id="A3-A4" from="A3" to="A4" priority="1">
        <lane id="A3-A4_0" index="0" speed="13.89" length="182.40" shape="1.60,410.40 1.60,592.80"/>
    </edge>
    <edge id="A3-B3" from="A3" to="B3" priority="4">
        <lane id="A3-B3_0" index="0" speed="13.89" length="182.40" shape="7.20,395.20 189.60,395.20"/>
        <lane id="A3-B3_1" index="1" speed="13.89" length="182.40" shape="7.20,398.40 189.60,398.40"/>
    </edge>
    <edge id="A3w-A3" from="A3w" to="A3" priority="4">
        <lane id="A3w-A3_0" index="0" speed="13.89" length="192.80" shape="-200.00,395.20 -7.20,395.20"/>
        <lane id="A3w-A3_1" index="1" speed="13.89" length="192.80" shape="-200.00,398.40 -7.20,398.40"/>
    </edge>
    <edge id="A4-A3" from="A4" to="A3" priority="1">
        <lane id="A4-A3_0" index="0" speed="13.89" length="182.40" shape="-1.60,592.80 -1.60,410.40"/>
    </edge>
    <edge id="A4-A4n" from="A4" to="A4n" priority="1">
        <lane id="A4-A4n_0" index="0" speed="13.89" length="192.80" shape="1.60,607.20 1.60,800.00"/>
    </edge>
    <edge id="A4-A4w" from="A4" to="A4w" priority="2">
        <lane id="A4-A4w_0" index="0" speed="13.89" length="192.80" shape="-7.20,601.60 -200.00,601.60"/>
    </edge>
    <edge id="A4-B4" from="A4" to="B4" priority="2">
        <lane id="A4-B4_0" index="0" speed="13.89" length="182.40" shape="7.20,598.40 189.60,598.40"/>
    </edge>
    <edge id="A4n-A4" from="A4n" to="A4" priority="1">
        <lane id="A4n-A4_0" index="0" speed="13.89" length="192.80" shape="-1.60,800.00 -1.60,607.20"/>
    </edge>
    <edge id="A4w-A4" from="A4w" to="A4" priority="2">
        <lane id="A4w-A4_0" index="0" speed="13.89" length="192.80" shape="-200.00,598.40 -7.20,598.40"/>
    </edge>
    <edge id="B1-A1" from="B1" to="A1" priority="2">
        <lane id="B1-A1_0" index="0" speed="13.89" length="182.40" shape="189.60,1.60 7.20,1.60"/>
    </edge>
    <edge id="B1-B1s" from="B1" to="B1s" priority="3">
        <lane id="B1-B1s_0" index="0" speed="13.89" length="192.80" shape="195.20,-7.20 195.20,-200.00"/>
        <lane id="B1-B1s_1" index="1" speed="13.89" length="192.80" shape="198.40,-7.20 198.40,-200.00"/>
    </edge>
    <edge id="B1-B2" from="B1" to="B2" priority="3">
        <lane id="B1-B2_0" index="0" speed="13.89" length="182.40" shape="204.80,7.20 204.80,189.60"/>
        <lane id="B1-B2_1" index="1" speed="13.89" length="182.40" shape="201.60,7.20 201.60,189.60"/>
    </edge>
    <edge id="B1-C1" from="B1" to="C1" priority="2">
        <lane id="B1-C1_0" index="0" speed="13.89" length="179.20" shape="210.40,-1.60 389.60,-1.60"/>
    </edge>
    <edge id="B1s-B1" from="B1s" to="B1" priority="3">
        <lane id="B1s-B1_0" index="0" speed="13.89" length="192.80" shape="204.80,-200.00 204.80,-7.20"/>
        <lane id="B1s-B1_1" index="1" speed="13.89" length="192.80" shape="201.60,-200.00 201.60,-7.20"/>
    </edge>
    <edge id="B2-A2" from="B2" to="A2" priority="4">
        <lane id="B2-A2_0" index="0" speed="13.89" length="182.40" shape="189.60,204.80 7.20,204.80"/>
        <lane id="B2-A2_1" index="1" speed="13.89" length="182.40" shape="189.60,201.60 7.20,201.60"/>
    </edge>
    <edge id="B2-B1" from="B2" to="B1" priority="3">
        <lane id="B2-B1_0" index="0" speed="13.89" length="182.40" shape="195.20,189.60 195.20,7.20"/>
        <lane id="B2-B1_1" index="1" speed="13.89" length="182.40" shape="198.40,189.60 198.40,7.20"/>
    </edge>
    <edge id="B2-B3" from="B2" to="B3" priority="3">
        <lane id="B2-B3_0" index="0" speed="13.89" length="179.20" shape="204.80,210.40 204.80,389.60"/>
        <lane id="B2-B3_1" index="1" speed="13.89" length="179.20" shape="201.60,210.40 201.60,389.60"/>
    </edge>
    <edge id="B2-C2" from="B2" to="C2" priority="4">
        <lane id="B2-C2_0" index="0" speed="13.89" length="179.20" shape="210.40,195.20 389.60,195.20"/>
        <lane id="B2-C2_1" index="1" speed="13.89" length="179.20" shape="210.40,198.40 389.60,198.40"/>
    </edge>
    <edge id="B3-A3" from="B3" to="A3" priority="4">
        <lane id="B3-A3_0" index="0" speed="13.89" length="182.40" shape="189.60,404.80 7.20,404.80"/>
        <lane id="B3-A3_1" index="1" speed="13.89" length="182.40" shape="189.60,401.60 7.20,401.60"/>
    </edge>
    <edge id="B3-B2" from="B3" to="B2" priority="3">
        <lane id="B3-B2_0" index="0" speed="13.89" length="179.20" shape="195.20,389.60 195.20,210.40"/>
        <lane id="B3-B2_1" index="1" speed="13.89" length="179.20" shape="198.40,389.60 198.40,210.40"/>
    </edge>
    <edge id="B3-B4" from="B3" to="B4" priority="3">
        <lane id="B3-B4_0" index="0" speed="13.89" length="182.40" shape="204.80,410.40 204.80,592.80"/>
        <lane id="B3-B4_1" index="1" speed="13.89" length="182.40" shape="201.60,410.40 201.60,592.80"/>
    </edge>
    <edge id="B3-C3" from="B3" to="C3" priority="4">
        <lane id="B3-C3_0" index="0" speed="13.89" length="179.20" shape="210.40,395.20 389.60,395.20"/>
        <lane id="B3-C3_1" index="1" speed="13.89" length="179.20" shape="210.40,398.40 389.60,398.40"/>
    </edge>
    <edge id="B4-A4" from="B4" to="A4" priority="2">
        <lane id="B4-A4_0" index="0" speed="13.89" length="182.40" shape="189.60,601.60 7.20,601.60"/>
    </edge>
    <edge id="B4-B3" from="B4" to="B3" priority="3">
        <lane id="B4-B3_0" index="0" speed="13.89" length="182.40" shape="195.20,592.80 195.20,410.40"/>
        <lane id="B4-B3_1" index="1" speed="13.89" length="182.40" shape="198.40,592.80 198.40,410.40"/>
    </edge>
    <edge id="B4-B4n" from="B4" to="B4n" priority="3">
        <lane id="B4-B4n_0" index="0" speed="13.89" length="192.80" shape="204.80,607.20 204.80,800.00"/>
        <lane id="B4-B4n_1" index="1" speed="13.89" length="192.80" shape="201.60,607.20 201.60,800.00"/>
    </edge>
    <edge id="B4-C4" from="B4" to="C4" priority="2">
        <lane id="B4-C4_0" index="0" speed="13.89" length="179.20" shape="210.40,598.40 389.60,598.40"/>
    </edge>
    <edge id="B4n-B4" from="B4n" to="B4" priority="3">
        <lane id="B4n-B4_0" index="0" speed="13.89" length="192.80" shape="195.20,800.00 195.20,607.20"/>
        <lane id="B4n-B4_1" index="1" speed="13.89" length="192.80" shape="198.40,800.00 198.40,607.20"/>
    </edge>
    <edge id="C1-B1" from="C1" to="B1" priority="2">
        <lane id="C1-B1_0" index="0" speed="13.89" length="179.20" shape="389.60,1.60 210.40,1.60"/>
    </edge>
    <edge id="C1-C1s" from="C1" to="C1s" priority="3">
        <lane id="C1-C1s_0" index="0" speed="13.89" length="192.80" shape="395.20,-7.20 395.20,-200.00"/>
        <lane id="C1-C1s_1" index="1" speed="13.89" length="192.80" shape="398.40,-7.20 398.40,-200.00"/>
    </edge>
    <edge id="C1-C2" from="C1" to="C2" priority="3">
        <lane id="C1-C2_0" index="0" speed="13.89" length="182.40" shape="404.80,7.20 404.80,189.60"/>
        <lane id="C1-C2_1" index="1" speed="13.89" length="182.40" shape="401.60,7.20 401.60,189.60"/>
    </edge>
    <edge id="C1-D1" from="C1" to="D1" priority="2">
        <lane id="C1-D1_0" index="0" speed="13.89" length="182.40" shape="410.40,-1.60 592.80,-1.60"/>
    </edge>
    <edge id="C1s-C1" from="C1s" to="C1" priority="3">
        <lane id="C1s-C1_0" index="0" speed="13.89" length="192.80" shape="404.80,-200.00 404.80,-7.20"/>
        <lane id="C1s-C1_1" index="1" speed="13.89" length="192.80" shape="401.60,-200.00 401.60,-7.20"/>
    </edge>
    <edge id="C2-B2" from="C2" to="B2" priority="4">
        <lane id="C2-B2_0" index="0" speed="13.89" length="179.20" shape="389.60,204.80 210.40,204.80"/>
        <lane id="C2-B2_1" index="1" speed="13.89" length="179.20" shape="389.60,201.60 210.40,201.60"/>
    </edge>
    <edge id="C2-C1" from="C2" to="C1" priority="3">
        <lane id="C2-C1_0" index="0" speed="13.89" length="182.40" shape="395.20,189.60 395.20,7.20"/>
        <lane id="C2-C1_1" index="1" speed="13.89" length="182.40" shape="398.40,189.60 398.40,7.20"/>
    </edge>
    <edge id="C2-C3" from="C2" to="C3" priority="3">
        <lane id="C2-C3_0" index="0" speed="13.89" length="179.20" shape="404.80,210.40 404.80,389.60"/>
        <lane id="C2-C3_1" index="1" speed="13.89" length="179.20" shape="401.60,210.40 401.60,389.60"/>
    </edge>
    <edge id="C2-D2" from="C2" to="D2" priority="4">
        <lane id="C2-D2_0" index="0" speed="13.89" length="182.40" shape="410.40,195.20 592.80,195.20"/>
        <lane id="C2-D2_1" index="1" speed="13.89" length="182.40" shape="410.40,198.40 592.80,198.40"/>
    </edge>
    <edge id="C3-B3" from="C3" to="B3" priority="4">
        <lane id="C3-B3_0" index="0" speed="13.89" length="179.20" shape="389.60,404.80 210.40,404.80"/>
        <lane id="C3-B3_1" index="1" speed="13.89" length="179.20" shape="389.60,401.60 210.40,401.60"/>
    </edge>
    <edge id="C3-C2" from="C3" to="C2" priority="3">
        <lane id="C3-C2_0" index="0" speed="13.89" length="179.20" shape="395.20,389.60 395.20,210.40"/>
        <lane id="C3-C2_1" index="1" speed="13.89" length="179.20" shape="398.40,389.60 398.40,210.40"/>
    </edge>
    <edge id="C3-C4" from="C3" to="C4" priority="3">
        <lane id="C3-C4_0" index="0" speed="13.89" length="182.40" shape="404.80,410.40 404.80,592.80"/>
        <lane id="C3-C4_1" index="1" speed="13.89" length="182.40" shape="401.60,410.40 401.60,592.80"/>
    </edge>
    <edge id="C3-D3" from="C3" to="D3" priority="4">
        <lane id="C3-D3_0" index="0" speed="13.89" length="182.40" shape="410.40,395.20 592.80,395.20"/>
        <lane id="C3-D3_1" index="1" speed="13.89" length="182.40" shape="410.40,398.40 592.80,398.40"/>
    </edge>
    <edge id="C4-B4" from="C4" to="B4" priority="2">
        <lane id="C4-B4_0" index="0" speed="13.89" length="179.20" shape="389.60,601.60 210.40,601.60"/>
    </edge>
    <edge id="C4-C3" from="C4" to="C3" priority="3">
        <lane id="C4-C3_0" index="0" speed="13.89" length="182.40" shape="395.20,592.80 395.20,410.40"/>
        <lane id="C4-C3_1" index="1" speed="13.89" length="182.40" shape="398.40,592.80 398.40,410.40"/>
    </edge>
    <edge id="C4-C4n" from="C4" to="C4n" priority="3">
        <lane id="C4-C4n_0" index="0" speed="13.89" length="192.80" shape="404.80,607.20 404.80,800.00"/>
        <lane id="C4-C4n_1" index="1" speed="13.89" length="192.80" shape="401.60,607.20 401.60,800.00"/>
    </edge>
    <edge id="C4-D4" from="C4" to="D4" priority="2">
        <lane id="C4-D4_0" index="0" speed="13.89" length="182.40" shape="410.40,598.40 592.80,598.40"/>
    </edge>
    <edge id="C4n-C4" from="C4n" to="C4" priority="3">
        <lane id="C4n-C4_0" index="0" speed="13.89" length="192.80" shape="395.20,800.00 395.20,607.20"/>
        <lane id="C4n-C4_1" index="1" speed="13.89" length="192.80" shape="398.40,800.00 398.40,607.20"/>
    </edge>
    <edge id="D1-C1" from="D1" to="C1" priority="2">
        <lane id="D1-C1_0" index="0" speed="13.89" length="182.40" shape="592.80,1.60 410.40,1.60"/>
    </edge>
    <edge id="D1-D1e" from="D1" to="D1e" priority="2">
        <lane id="D1-D1e_0" index="0" speed="13.89" length="192.80" shape="607.20,-1.60 800.00,-1.60"/>
    </edge>
    <edge id="D1-D1s" from="D1" to="D1s" priority="1">
        <lane id="D1-D1s_0" index="0" speed="13.89" length="192.80" shape="598.40,-7.20 598.40,-200.00"/>
    </edge>
    <edge id="D1-D2" from="D1" to="D2" priority="1">
        <lane id="D1-D2_0" index="0" speed="13.89" length="182.40" shape="601.60,7.20 601.60,189.60"/>
    </edge>
    <edge id="D1e-D1" from="D1e" to="D1" priority="2">
        <lane id="D1e-D1_0" index="0" speed="13.89" length="192.80" shape="800.00,1.60 607.20,1.60"/>
    </edge>
    <edge id="D1s-D1" from="D1s" to="D1" priority="1">
        <lane id="D1s-D1_0" index="0" speed="13.89" length="192.80" shape="601.60,-200.00 601.60,-7.20"/>
    </edge>
    <edge id="D2-C2" from="D2" to="C2" priority="4">
        <lane id="D2-C2_0" index="0" speed="13.89" length="182.40" shape="592.80,204.80 410.40,204.80"/>
        <lane id="D2-C2_1" index="1" speed="13.89" length="182.40" shape="592.80,201.60 410.40,201.60"/>
    </edge>
    <edge id="D2-D1" from="D2" to="D1" priority="1">
        <lane id="D2-D1_0" index="0" speed="13.89" length="182.40" shape="598.40,189.60 598.40,7.20"/>
    </edge>
    <edge id="D2-D2e" from="D2" to="D2e" priority="4">
        <lane id="D2-D2e_0" index="0" speed="13.89" length="192.80" shape="607.20,195.20 800.00,195.20"/>
        <lane id="D2-D2e_1" index="1" speed="13.89" length="192.80" shape="607.20,198.40 800.00,198.40"/>
    </edge>
    <edge id="D2-D3" from="D2" to="D3" priority="1">
        <lane id="D2-D3_0" index="0" speed="13.89" length="179.20" shape="601.60,210.40 601.60,389.60"/>
    </edge>
    <edge id="D2e-D2" from="D2e" to="D2" priority="4">
        <lane id="D2e-D2_0" index="0" speed="13.89" length="192.80" shape="800.00,204.80 607.20,204.80"/>
        <lane id="D2e-D2_1" index="1" speed="13.89" length="192.80" shape="800.00,201.60 607.20,201.60"/>
    </edge>
    <edge id="D3-C3" from="D3" to="C3" priority="4">
        <lane id="D3-C3_0" index="0" speed="13.89" length="182.40" shape="592.80,404.80 410.40,404.80"/>
        <lane id="D3-C3_1" index="1" speed="13.89" length="182.40" shape="592.80,401.60 410.40,401.60"/>
    </edge>
    <edge id="D3-D2" from="D3" to="D2" priority="1">
        <lane id="D3-D2_0" index="0" speed="13.89" length="179.20" shape="598.40,389.60 598.40,210.40"/>
    </edge>
    <edge id="D3-D3e" from="D3" to="D3e" priority="4">
        <lane id="D3-D3e_0" index="0" speed="13.89" length="192.80" shape="607.20,395.20 800.00,395.20"/>
        <lane id="D3-D3e_1" index="1" speed="13.89" length="192.80" shape="607.20,398.40 800.00,398.40"/>
    </edge>
    <edge id="D3-D4" from="D3" to="D4" priority="1">
        <lane id="D3-D4_0" index="0" speed="13.89" length="182.40" shape="601.60,410.40 601.60,592.80"/>
    </edge>
    <edge id="D3e-D3" from="D3e" to="D3" priority="4">
        <lane id="D3e-D3_0" index="0" speed="13.89" length="192.80" shape="800.00,404.80 607.20,404.80"/>
        <lane id="D3e-D3_1" index="1" speed="13.89" length="192.80" shape="800.00,401.60 607.20,401.60"/>
    </edge>
    <edge id="D4-C4" from="D4" to="C4" priority="2">
        <lane id="D4-C4_0" index="0" speed="13.89" length="182.40" shape="592.80,601.60 410.40,601.60"/>
    </edge>
    <edge id="D4-D3" from="D4" to="D3" priority="1">
        <lane id="D4-D3_0" index="0" speed="13.89" length="182.40" shape="598.40,592.80 598.40,410.40"/>
    </edge>
    <edge id="D4-D4e" from="D4" to="D4e" priority="2">
        <lane id="D4-D4e_0" index="0" speed="13.89" length="192.80" shape="607.20,598.40 800.00,598.40"/>
    </edge>
    <edge id="D4-D4n" from="D4" to="D4n" priority="1">
        <lane id="D4-D4n_0" index="0" speed="13.89" length="192.80" shape="601.60,607.20 601.60,800.00"/>
    </edge>
    <edge id="D4e-D4" from="D4e" to="D4" priority="2">
        <lane id="D4e-D4_0" index="0" speed="13.89" length="192.80" shape="800.00,601.60 607.20,601.60"/>
    </edge>
    <edge id="D4n-D4" from="D4n" to="D4" priority="1">
        <lane id="D4n-D4_0" index="0" speed="13.89" length="192.80" shape="598.40,800.00 598.40,607.20"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="A4" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="42" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="42" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyy"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="42" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="42" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyy"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="0.00" y="0.00" incLanes="A2-A1_0 B1-A1_0 A1s-A1_0 A1w-A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_12_0 :A1_3_0 :A1_4_0 :A1_13_0 :A1_6_0 :A1_7_0 :A1_14_0 :A1_9_0 :A1_10_0 :A1_15_0" shape="-3.20,7.20 3.20,7.20 3.64,4.98 4.20,4.20 4.98,3.64 5.98,3.31 7.20,3.20 7.20,-3.20 4.98,-3.64 4.20,-4.20 3.64,-4.98 3.31,-5.98 3.20,-7.20 -3.20,-7.20 -3.64,-4.98 -4.20,-4.20 -4.98,-3.64 -5.98,-3.31 -7.20,-3.20 -7.20,3.20 -4.98,3.64 -4.20,4.20 -3.64,4.98 -3.31,5.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="A1s" type="dead_end" x="0.00" y="-200.00" incLanes="A1-A1s_0" intLanes="" shape="0.00,-200.00 -3.20,-200.00 0.00,-200.00"/>
    <junction id="A1w" type="dead_end" x="-200.00" y="0.00" incLanes="A1-A1w_0" intLanes="" shape="-200.00,0.00 -200.00,3.20 -200.00,0.00"/>
    <junction id="A2" type="traffic_light" x="0.00" y="200.00" incLanes="A3-A2_0 B2-A2_0 B2-A2_1 A1-A2_0 A2w-A2_0 A2w-A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_14_0 :A2_3_0 :A2_4_0 :A2_4_1 :A2_15_0 :A2_7_0 :A2_8_0 :A2_16_0 :A2_10_0 :A2_11_0 :A2_11_1 :A2_17_0" shape="-3.20,210.40 3.20,210.40 3.64,208.18 4.20,207.40 4.98,206.84 5.98,206.51 7.20,206.40 7.20,193.60 4.98,193.16 4.20,192.60 3.64,191.82 3.31,190.82 3.20,189.60 -3.20,189.60 -3.64,191.82 -4.20,192.60 -4.98,193.16 -5.98,193.49 -7.20,193.60 -7.20,206.40 -4.98,206.84 -4.20,207.40 -3.64,208.18 -3.31,209.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="A2w" type="dead_end" x="-200.00" y="200.00" incLanes="A2-A2w_0 A2-A2w_1" intLanes="" shape="-200.00,200.00 -200.00,206.40 -200.00,200.00"/>
    <junction id="A3" type="traffic_light" x="0.00" y="400.00" incLanes="A4-A3_0 B3-A3_0 B3-A3_1 A2-A3_0 A3w-A3_0 A3w-A3_1" intLanes=":A3_0_0 :A3_1_0 :A3_14_0 :A3_3_0 :A3_4_0 :A3_4_1 :A3_15_0 :A3_7_0 :A3_8_0 :A3_16_0 :A3_10_0 :A3_11_0 :A3_11_1 :A3_17_0" shape="-3.20,410.40 3.20,410.40 3.64,408.18 4.20,407.40 4.98,406.84 5.98,406.51 7.20,406.40 7.20,393.60 4.98,393.16 4.20,392.60 3.64,391.82 3.31,390.82 3.20,389.60 -3.20,389.60 -3.64,391.82 -4.20,392.60 -4.98,393.16 -5.98,393.49 -7.20,393.60 -7.20,406.40 -4.98,406.84 -4.20,407.40 -3.64,408.18 -3.31,409.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="A3w" type="dead_end" x="-200.00" y="400.00" incLanes="A3-A3w_0 A3-A3w_1" intLanes="" shape="-200.00,400.00 -200.00,406.40 -200.00,400.00"/>
    <junction id="A4" type="traffic_light" x="0.00" y="600.00" incLanes="A4n-A4_0 B4-A4_0 A3-A4_0 A4w-A4_0" intLanes=":A4_0_0 :A4_1_0 :A4_12_0 :A4_3_0 :A4_4_0 :A4_13_0 :A4_6_0 :A4_7_0 :A4_14_0 :A4_9_0 :A4_10_0 :A4_15_0" shape="-3.20,607.20 3.20,607.20 3.64,604.98 4.20,604.20 4.98,603.64 5.98,603.31 7.20,603.20 7.20,596.80 4.98,596.36 4.20,595.80 3.64,595.02 3.31,594.02 3.20,592.80 -3.20,592.80 -3.64,595.02 -4.20,595.80 -4.98,596.36 -5.98,596.69 -7.20,596.80 -7.20,603.20 -4.98,603.64 -4.20,604.20 -3.64,604.98 -3.31,605.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="A4n" type="dead_end" x="0.00" y="800.00" incLanes="A4-A4n_0" intLanes="" shape="0.00,800.00 3.20,800.00 0.00,800.00"/>
    <junction id="A4w" type="dead_end" x="-200.00" y="600.00" incLanes="A4-A4w_0" intLanes="" shape="-200.00,600.00 -200.00,603.20 -200.00,600.00"/>
    <junction id="B1" type="traffic_light" x="200.00" y="0.00" incLanes="B2-B1_0 B2-B1_1 C1-B1_0 B1s-B1_0 B1s-B1_1 A1-B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_14_0 :B1_4_0 :B1_5_0 :B1_15_0 :B1_7_0 :B1_8_0 :B1_8_1 :B1_16_0 :B1_11_0 :B1_12_0 :B1_17_0" shape="193.60,7.20 206.40,7.20 206.84,4.98 207.40,4.20 208.18,3.64 209.18,3.31 210.40,3.20 210.40,-3.20 208.18,-3.64 207.40,-4.20 206.84,-4.98 206.51,-5.98 206.40,-7.20 193.60,-7.20 193.16,-4.98 192.60,-4.20 191.82,-3.64 190.82,-3.31 189.60,-3.20 189.60,3.20 191.82,3.64 192.60,4.20 193.16,4.98 193.49,5.98">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001111000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="B1s" type="dead_end" x="200.00" y="-200.00" incLanes="B1-B1s_0 B1-B1s_1" intLanes="" shape="200.00,-200.00 193.60,-200.00 200.00,-200.00"/>
    <junction id="B2" type="traffic_light" x="200.00" y="200.00" incLanes="B3-B2_0 B3-B2_1 C2-B2_0 C2-B2_1 B1-B2_0 B1-B2_1 A2-B2_0 A2-B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_16_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_17_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_18_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_19_0" shape="193.60,210.40 206.40,210.40 206.84,208.18 207.40,207.40 208.18,206.84 209.18,206.51 210.40,206.40 210.40,193.60 208.18,193.16 207.40,192.60 206.84,191.82 206.51,190.82 206.40,189.60 193.60,189.60 193.16,191.82 192.60,192.60 191.82,193.16 190.82,193.49 189.60,193.60 189.60,206.40 191.82,206.84 192.60,207.40 193.16,208.18 193.49,209.18">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000100000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B3" type="traffic_light" x="200.00" y="400.00" incLanes="B4-B3_0 B4-B3_1 C3-B3_0 C3-B3_1 B2-B3_0 B2-B3_1 A3-B3_0 A3-B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_16_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_17_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_18_0 :B3_12_0 :B3_13_0 :B3_13_1 :B3_19_0" shape="193.60,410.40 206.40,410.40 206.84,408.18 207.40,407.40 208.18,406.84 209.18,406.51 210.40,406.40 210.40,393.60 208.18,393.16 207.40,392.60 206.84,391.82 206.51,390.82 206.40,389.60 193.60,389.60 193.16,391.82 192.60,392.60 191.82,393.16 190.82,393.49 189.60,393.60 189.60,406.40 191.82,406.84 192.60,407.40 193.16,408.18 193.49,409.18">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000100000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B4" type="traffic_light" x="200.00" y="600.00" incLanes="B4n-B4_0 B4n-B4_1 C4-B4_0 B3-B4_0 B3-B4_1 A4-B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_14_0 :B4_4_0 :B4_5_0 :B4_15_0 :B4_7_0 :B4_8_0 :B4_8_1 :B4_16_0 :B4_11_0 :B4_12_0 :B4_17_0" shape="193.60,607.20 206.40,607.20 206.84,604.98 207.40,604.20 208.18,603.64 209.18,603.31 210.40,603.20 210.40,596.80 208.18,596.36 207.40,595.80 206.84,595.02 206.51,594.02 206.40,592.80 193.60,592.80 193.16,595.02 192.60,595.80 191.82,596.36 190.82,596.69 189.60,596.80 189.60,603.20 191.82,603.64 192.60,604.20 193.16,604.98 193.49,605.98">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001111000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="B4n" type="dead_end" x="200.00" y="800.00" incLanes="B4-B4n_0 B4-B4n_1" intLanes="" shape="200.00,800.00 206.40,800.00 200.00,800.00"/>
    <junction id="C1" type="traffic_light" x="400.00" y="0.00" incLanes="C2-C1_0 C2-C1_1 D1-C1_0 C1s-C1_0 C1s-C1_1 B1-C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_14_0 :C1_4_0 :C1_5_0 :C1_15_0 :C1_7_0 :C1_8_0 :C1_8_1 :C1_16_0 :C1_11_0 :C1_12_0 :C1_17_0" shape="393.60,7.20 406.40,7.20 406.84,4.98 407.40,4.20 408.18,3.64 409.18,3.31 410.40,3.20 410.40,-3.20 408.18,-3.64 407.40,-4.20 406.84,-4.98 406.51,-5.98 406.40,-7.20 393.60,-7.20 393.16,-4.98 392.60,-4.20 391.82,-3.64 390.82,-3.31 389.60,-3.20 389.60,3.20 391.82,3.64 392.60,4.20 393.16,4.98 393.49,5.98">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001111000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="C1s" type="dead_end" x="400.00" y="-200.00" incLanes="C1-C1s_0 C1-C1s_1" intLanes="" shape="400.00,-200.00 393.60,-200.00 400.00,-200.00"/>
    <junction id="C2" type="traffic_light" x="400.00" y="200.00" incLanes="C3-C2_0 C3-C2_1 D2-C2_0 D2-C2_1 C1-C2_0 C1-C2_1 B2-C2_0 B2-C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_16_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_17_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_18_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_19_0" shape="393.60,210.40 406.40,210.40 406.84,208.18 407.40,207.40 408.18,206.84 409.18,206.51 410.40,206.40 410.40,193.60 408.18,193.16 407.40,192.60 406.84,191.82 406.51,190.82 406.40,189.60 393.60,189.60 393.16,191.82 392.60,192.60 391.82,193.16 390.82,193.49 389.60,193.60 389.60,206.40 391.82,206.84 392.60,207.40 393.16,208.18 393.49,209.18">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000100000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C3" type="traffic_light" x="400.00" y="400.00" incLanes="C4-C3_0 C4-C3_1 D3-C3_0 D3-C3_1 C2-C3_0 C2-C3_1 B3-C3_0 B3-C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_16_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_17_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_18_0 :C3_12_0 :C3_13_0 :C3_13_1 :C3_19_0" shape="393.60,410.40 406.40,410.40 406.84,408.18 407.40,407.40 408.18,406.84 409.18,406.51 410.40,406.40 410.40,393.60 408.18,393.16 407.40,392.60 406.84,391.82 406.51,390.82 406.40,389.60 393.60,389.60 393.16,391.82 392.60,392.60 391.82,393.16 390.82,393.49 389.60,393.60 389.60,406.40 391.82,406.84 392.60,407.40 393.16,408.18 393.49,409.18">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000100000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C4" type="traffic_light" x="400.00" y="600.00" incLanes="C4n-C4_0 C4n-C4_1 D4-C4_0 C3-C4_0 C3-C4_1 B4-C4_0" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_14_0 :C4_4_0 :C4_5_0 :C4_15_0 :C4_7_0 :C4_8_0 :C4_8_1 :C4_16_0 :C4_11_0 :C4_12_0 :C4_17_0" shape="393.60,607.20 406.40,607.20 406.84,604.98 407.40,604.20 408.18,603.64 409.18,603.31 410.40,603.20 410.40,596.80 408.18,596.36 407.40,595.80 406.84,595.02 406.51,594.02 406.40,592.80 393.60,592.80 393.16,595.02 392.60,595.80 391.82,596.36 390.82,596.69 389.60,596.80 389.60,603.20 391.82,603.64 392.60,604.20 393.16,604.98 393.49,605.98">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001111000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="C4n" type="dead_end" x="400.00" y="800.00" incLanes="C4-C4n_0 C4-C4n_1" intLanes="" shape="400.00,800.00 406.40,800.00 400.00,800.00"/>
    <junction id="D1" type="traffic_light" x="600.00" y="0.00" incLanes="D2-D1_0 D1e-D1_0 D1s-D1_0 C1-D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_12_0 :D1_3_0 :D1_4_0 :D1_13_0 :D1_6_0 :D1_7_0 :D1_14_0 :D1_9_0 :D1_10_0 :D1_15_0" shape="596.80,7.20 603.20,7.20 603.64,4.98 604.20,4.20 604.98,3.64 605.98,3.31 607.20,3.20 607.20,-3.20 604.98,-3.64 604.20,-4.20 603.64,-4.98 603.31,-5.98 603.20,-7.20 596.80,-7.20 596.36,-4.98 595.80,-4.20 595.02,-3.64 594.02,-3.31 592.80,-3.20 592.80,3.20 595.02,3.64 595.80,4.20 596.36,4.98 596.69,5.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D1e" type="dead_end" x="800.00" y="0.00" incLanes="D1-D1e_0" intLanes="" shape="800.00,0.00 800.00,-3.20 800.00,0.00"/>
    <junction id="D1s" type="dead_end" x="600.00" y="-200.00" incLanes="D1-D1s_0" intLanes="" shape="600.00,-200.00 596.80,-200.00 600.00,-200.00"/>
    <junction id="D2" type="traffic_light" x="600.00" y="200.00" incLanes="D3-D2_0 D2e-D2_0 D2e-D2_1 D1-D2_0 C2-D2_0 C2-D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_14_0 :D2_3_0 :D2_4_0 :D2_4_1 :D2_15_0 :D2_7_0 :D2_8_0 :D2_16_0 :D2_10_0 :D2_11_0 :D2_11_1 :D2_17_0" shape="596.80,210.40 603.20,210.40 603.64,208.18 604.20,207.40 604.98,206.84 605.98,206.51 607.20,206.40 607.20,193.60 604.98,193.16 604.20,192.60 603.64,191.82 603.31,190.82 603.20,189.60 596.80,189.60 596.36,191.82 595.80,192.60 595.02,193.16 594.02,193.49 592.80,193.60 592.80,206.40 595.02,206.84 595.80,207.40 596.36,208.18 596.69,209.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="D2e" type="dead_end" x="800.00" y="200.00" incLanes="D2-D2e_0 D2-D2e_1" intLanes="" shape="800.00,200.00 800.00,193.60 800.00,200.00"/>
    <junction id="D3" type="traffic_light" x="600.00" y="400.00" incLanes="D4-D3_0 D3e-D3_0 D3e-D3_1 D2-D3_0 C3-D3_0 C3-D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_14_0 :D3_3_0 :D3_4_0 :D3_4_1 :D3_15_0 :D3_7_0 :D3_8_0 :D3_16_0 :D3_10_0 :D3_11_0 :D3_11_1 :D3_17_0" shape="596.80,410.40 603.20,410.40 603.64,408.18 604.20,407.40 604.98,406.84 605.98,406.51 607.20,406.40 607.20,393.60 604.98,393.16 604.20,392.60 603.64,391.82 603.31,390.82 603.20,389.60 596.80,389.60 596.36,391.82 595.80,392.60 595.02,393.16 594.02,393.49 592.80,393.60 592.80,406.40 595.02,406.84 595.80,407.40 596.36,408.18 596.69,409.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="D3e" type="dead_end" x="800.00" y="400.00" incLanes="D3-D3e_0 D3-D3e_1" intLanes="" shape="800.00,400.00 800.00,393.60 800.00,400.00"/>
    <junction id="D4" type="traffic_light" x="600.00" y="600.00" incLanes="D4n-D4_0 D4e-D4_0 D3-D4_0 C4-D4_0" intLanes=":D4_0_0 :D4_1_0 :D4_12_0 :D4_3_0 :D4_4_0 :D4_13_0 :D4_6_0 :D4_7_0 :D4_14_0 :D4_9_0 :D4_10_0 :D4_15_0" shape="596.80,607.20 603.20,607.20 603.64,604.98 604.20,604.20 604.98,603.64 605.98,603.31 607.20,603.20 607.20,596.80 604.98,596.36 604.20,595.80 603.64,595.02 603.31,594.02 603.20,592.80 596.80,592.80 596.36,595.02 595.80,595.80 595.02,596.36 594.02,596.69 592.80,596.80 592.80,603.20 595.02,603.64 595.80,604.20 596.36,604.98 596.69,605.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D4e" type="dead_end" x="800.00" y="600.00" incLanes="D4-D4e_0" intLanes="" shape="800.00,600.00 800.00,596.80 800.00,600.00"/>
    <junction id="D4n" type="dead_end" x="600.00" y="800.00" incLanes="D4-D4n_0" intLanes="" shape="600.00,800.00 603.20,800.00 600.00,800.00"/>

    <junction id=":A1_12_0" type="internal" x="-0.96" y="3.20" incLanes=":A1_2_0 A1s-A1_0" intLanes=":A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_10_0 :A1_11_0"/>
    <junction id=":A1_13_0" type="internal" x="3.20" y="0.96" incLanes=":A1_5_0 A1w-A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0"/>
    <junction id=":A1_14_0" type="internal" x="0.96" y="-3.20" incLanes=":A1_8_0 A2-A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_4_0 :A1_5_0 :A1_10_0 :A1_11_0"/>
    <junction id=":A1_15_0" type="internal" x="-3.20" y="-0.96" incLanes=":A1_11_0 B1-A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_7_0 :A1_8_0"/>
    <junction id=":A2_14_0" type="internal" x="-0.94" y="204.89" incLanes=":A2_2_0 A1-A2_0" intLanes=":A2_4_0 :A2_4_1 :A2_6_0 :A2_7_0 :A2_8_0 :A2_11_0 :A2_11_1 :A2_13_0"/>
    <junction id=":A2_15_0" type="internal" x="3.56" y="200.89" incLanes=":A2_6_0 A2w-A2_0 A2w-A2_1" intLanes=":A2_1_0 :A2_2_0 :A2_8_0 :A2_9_0 :A2_10_0 :A2_11_0 :A2_11_1"/>
    <junction id=":A2_16_0" type="internal" x="0.94" y="195.11" incLanes=":A2_9_0 A3-A2_0" intLanes=":A2_0_0 :A2_1_0 :A2_4_0 :A2_4_1 :A2_6_0 :A2_11_0 :A2_11_1 :A2_13_0"/>
    <junction id=":A2_17_0" type="internal" x="-3.56" y="199.11" incLanes=":A2_13_0 B2-A2_0 B2-A2_1" intLanes=":A2_1_0 :A2_2_0 :A2_3_0 :A2_4_0 :A2_4_1 :A2_8_0 :A2_9_0"/>
    <junction id=":A3_14_0" type="internal" x="-0.94" y="404.89" incLanes=":A3_2_0 A2-A3_0" intLanes=":A3_4_0 :A3_4_1 :A3_6_0 :A3_7_0 :A3_8_0 :A3_11_0 :A3_11_1 :A3_13_0"/>
    <junction id=":A3_15_0" type="internal" x="3.56" y="400.89" incLanes=":A3_6_0 A3w-A3_0 A3w-A3_1" intLanes=":A3_1_0 :A3_2_0 :A3_8_0 :A3_9_0 :A3_10_0 :A3_11_0 :A3_11_1"/>
    <junction id=":A3_16_0" type="internal" x="0.94" y="395.11" incLanes=":A3_9_0 A4-A3_0" intLanes=":A3_0_0 :A3_1_0 :A3_4_0 :A3_4_1 :A3_6_0 :A3_11_0 :A3_11_1 :A3_13_0"/>
    <junction id=":A3_17_0" type="internal" x="-3.56" y="399.11" incLanes=":A3_13_0 B3-A3_0 B3-A3_1" intLanes=":A3_1_0 :A3_2_0 :A3_3_0 :A3_4_0 :A3_4_1 :A3_8_0 :A3_9_0"/>
    <junction id=":A4_12_0" type="internal" x="-0.96" y="603.20" incLanes=":A4_2_0 A3-A4_0" intLanes=":A4_4_0 :A4_5_0 :A4_6_0 :A4_7_0 :A4_10_0 :A4_11_0"/>
    <junction id=":A4_13_0" type="internal" x="3.20" y="600.96" incLanes=":A4_5_0 A4w-A4_0" intLanes=":A4_1_0 :A4_2_0 :A4_7_0 :A4_8_0 :A4_9_0 :A4_10_0"/>
    <junction id=":A4_14_0" type="internal" x="0.96" y="596.80" incLanes=":A4_8_0 A4n-A4_0" intLanes=":A4_0_0 :A4_1_0 :A4_4_0 :A4_5_0 :A4_10_0 :A4_11_0"/>
    <junction id=":A4_15_0" type="internal" x="-3.20" y="599.04" incLanes=":A4_11_0 B4-A4_0" intLanes=":A4_1_0 :A4_2_0 :A4_3_0 :A4_4_0 :A4_7_0 :A4_8_0"/>
    <junction id=":B1_14_0" type="internal" x="199.11" y="3.56" incLanes=":B1_3_0 B1s-B1_0 B1s-B1_1" intLanes=":B1_5_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_8_1 :B1_12_0 :B1_13_0"/>
    <junction id=":B1_15_0" type="internal" x="204.89" y="0.94" incLanes=":B1_6_0 A1-B1_0" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_8_0 :B1_8_1 :B1_10_0 :B1_11_0 :B1_12_0"/>
    <junction id=":B1_16_0" type="internal" x="200.89" y="-3.56" incLanes=":B1_10_0 B2-B1_0 B2-B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_6_0 :B1_12_0 :B1_13_0"/>
    <junction id=":B1_17_0" type="internal" x="195.11" y="-0.94" incLanes=":B1_13_0 C1-B1_0" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_8_0 :B1_8_1 :B1_10_0"/>
    <junction id=":B2_16_0" type="internal" x="199.11" y="205.44" incLanes=":B2_3_0 B1-B2_0 B1-B2_1" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_17_0" type="internal" x="205.44" y="200.89" incLanes=":B2_7_0 A2-B2_0 A2-B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_9_0 :B2_9_1 :B2_11_0 :B2_12_0 :B2_13_0 :B2_13_1"/>
    <junction id=":B2_18_0" type="internal" x="200.89" y="194.56" incLanes=":B2_11_0 B3-B2_0 B3-B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_19_0" type="internal" x="194.56" y="199.11" incLanes=":B2_15_0 C2-B2_0 C2-B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_9_0 :B2_9_1 :B2_11_0"/>
    <junction id=":B3_16_0" type="internal" x="199.11" y="405.44" incLanes=":B3_3_0 B2-B3_0 B2-B3_1" intLanes=":B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_17_0" type="internal" x="205.44" y="400.89" incLanes=":B3_7_0 A3-B3_0 A3-B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_9_0 :B3_9_1 :B3_11_0 :B3_12_0 :B3_13_0 :B3_13_1"/>
    <junction id=":B3_18_0" type="internal" x="200.89" y="394.56" incLanes=":B3_11_0 B4-B3_0 B4-B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_5_0 :B3_5_1 :B3_7_0 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_19_0" type="internal" x="194.56" y="399.11" incLanes=":B3_15_0 C3-B3_0 C3-B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_9_0 :B3_9_1 :B3_11_0"/>
    <junction id=":B4_14_0" type="internal" x="199.11" y="603.56" incLanes=":B4_3_0 B3-B4_0 B3-B4_1" intLanes=":B4_5_0 :B4_6_0 :B4_7_0 :B4_8_0 :B4_8_1 :B4_12_0 :B4_13_0"/>
    <junction id=":B4_15_0" type="internal" x="204.89" y="600.94" incLanes=":B4_6_0 A4-B4_0" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_8_0 :B4_8_1 :B4_10_0 :B4_11_0 :B4_12_0"/>
    <junction id=":B4_16_0" type="internal" x="200.89" y="596.44" incLanes=":B4_10_0 B4n-B4_0 B4n-B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_5_0 :B4_6_0 :B4_12_0 :B4_13_0"/>
    <junction id=":B4_17_0" type="internal" x="195.11" y="599.06" incLanes=":B4_13_0 C4-B4_0" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_4_0 :B4_5_0 :B4_8_0 :B4_8_1 :B4_10_0"/>
    <junction id=":C1_14_0" type="internal" x="399.11" y="3.56" incLanes=":C1_3_0 C1s-C1_0 C1s-C1_1" intLanes=":C1_5_0 :C1_6_0 :C1_7_0 :C1_8_0 :C1_8_1 :C1_12_0 :C1_13_0"/>
    <junction id=":C1_15_0" type="internal" x="404.89" y="0.94" incLanes=":C1_6_0 B1-C1_0" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_8_0 :C1_8_1 :C1_10_0 :C1_11_0 :C1_12_0"/>
    <junction id=":C1_16_0" type="internal" x="400.89" y="-3.56" incLanes=":C1_10_0 C2-C1_0 C2-C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_6_0 :C1_12_0 :C1_13_0"/>
    <junction id=":C1_17_0" type="internal" x="395.11" y="-0.94" incLanes=":C1_13_0 D1-C1_0" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_8_0 :C1_8_1 :C1_10_0"/>
    <junction id=":C2_16_0" type="internal" x="399.11" y="205.44" incLanes=":C2_3_0 C1-C2_0 C1-C2_1" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_17_0" type="internal" x="405.44" y="200.89" incLanes=":C2_7_0 B2-C2_0 B2-C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_9_0 :C2_9_1 :C2_11_0 :C2_12_0 :C2_13_0 :C2_13_1"/>
    <junction id=":C2_18_0" type="internal" x="400.89" y="194.56" incLanes=":C2_11_0 C3-C2_0 C3-C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_19_0" type="internal" x="394.56" y="199.11" incLanes=":C2_15_0 D2-C2_0 D2-C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_9_0 :C2_9_1 :C2_11_0"/>
    <junction id=":C3_16_0" type="internal" x="399.11" y="405.44" incLanes=":C3_3_0 C2-C3_0 C2-C3_1" intLanes=":C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_17_0" type="internal" x="405.44" y="400.89" incLanes=":C3_7_0 B3-C3_0 B3-C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_9_0 :C3_9_1 :C3_11_0 :C3_12_0 :C3_13_0 :C3_13_1"/>
    <junction id=":C3_18_0" type="internal" x="400.89" y="394.56" incLanes=":C3_11_0 C4-C3_0 C4-C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_5_0 :C3_5_1 :C3_7_0 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_19_0" type="internal" x="394.56" y="399.11" incLanes=":C3_15_0 D3-C3_0 D3-C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_9_0 :C3_9_1 :C3_11_0"/>
    <junction id=":C4_14_0" type="internal" x="399.11" y="603.56" incLanes=":C4_3_0 C3-C4_0 C3-C4_1" intLanes=":C4_5_0 :C4_6_0 :C4_7_0 :C4_8_0 :C4_8_1 :C4_12_0 :C4_13_0"/>
    <junction id=":C4_15_0" type="internal" x="404.89" y="600.94" incLanes=":C4_6_0 B4-C4_0" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_8_0 :C4_8_1 :C4_10_0 :C4_11_0 :C4_12_0"/>
    <junction id=":C4_16_0" type="internal" x="400.89" y="596.44" incLanes=":C4_10_0 C4n-C4_0 C4n-C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_5_0 :C4_6_0 :C4_12_0 :C4_13_0"/>
    <junction id=":C4_17_0" type="internal" x="395.11" y="599.06" incLanes=":C4_13_0 D4-C4_0" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_4_0 :C4_5_0 :C4_8_0 :C4_8_1 :C4_10_0"/>
    <junction id=":D1_12_0" type="internal" x="599.04" y="3.20" incLanes=":D1_2_0 D1s-D1_0" intLanes=":D1_4_0 :D1_5_0 :D1_6_0 :D1_7_0 :D1_10_0 :D1_11_0"/>
    <junction id=":D1_13_0" type="internal" x="603.20" y="0.96" incLanes=":D1_5_0 C1-D1_0" intLanes=":D1_1_0 :D1_2_0 :D1_7_0 :D1_8_0 :D1_9_0 :D1_10_0"/>
    <junction id=":D1_14_0" type="internal" x="600.96" y="-3.20" incLanes=":D1_8_0 D2-D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_4_0 :D1_5_0 :D1_10_0 :D1_11_0"/>
    <junction id=":D1_15_0" type="internal" x="596.80" y="-0.96" incLanes=":D1_11_0 D1e-D1_0" intLanes=":D1_1_0 :D1_2_0 :D1_3_0 :D1_4_0 :D1_7_0 :D1_8_0"/>
    <junction id=":D2_14_0" type="internal" x="599.06" y="204.89" incLanes=":D2_2_0 D1-D2_0" intLanes=":D2_4_0 :D2_4_1 :D2_6_0 :D2_7_0 :D2_8_0 :D2_11_0 :D2_11_1 :D2_13_0"/>
    <junction id=":D2_15_0" type="internal" x="603.56" y="200.89" incLanes=":D2_6_0 C2-D2_0 C2-D2_1" intLanes=":D2_1_0 :D2_2_0 :D2_8_0 :D2_9_0 :D2_10_0 :D2_11_0 :D2_11_1"/>
    <junction id=":D2_16_0" type="internal" x="600.94" y="195.11" incLanes=":D2_9_0 D3-D2_0" intLanes=":D2_0_0 :D2_1_0 :D2_4_0 :D2_4_1 :D2_6_0 :D2_11_0 :D2_11_1 :D2_13_0"/>
    <junction id=":D2_17_0" type="internal" x="596.44" y="199.11" incLanes=":D2_13_0 D2e-D2_0 D2e-D2_1" intLanes=":D2_1_0 :D2_2_0 :D2_3_0 :D2_4_0 :D2_4_1 :D2_8_0 :D2_9_0"/>
    <junction id=":D3_14_0" type="internal" x="599.06" y="404.89" incLanes=":D3_2_0 D2-D3_0" intLanes=":D3_4_0 :D3_4_1 :D3_6_0 :D3_7_0 :D3_8_0 :D3_11_0 :D3_11_1 :D3_13_0"/>
    <junction id=":D3_15_0" type="internal" x="603.56" y="400.89" incLanes=":D3_6_0 C3-D3_0 C3-D3_1" intLanes=":D3_1_0 :D3_2_0 :D3_8_0 :D3_9_0 :D3_10_0 :D3_11_0 :D3_11_1"/>
    <junction id=":D3_16_0" type="internal" x="600.94" y="395.11" incLanes=":D3_9_0 D4-D3_0" intLanes=":D3_0_0 :D3_1_0 :D3_4_0 :D3_4_1 :D3_6_0 :D3_11_0 :D3_11_1 :D3_13_0"/>
    <junction id=":D3_17_0" type="internal" x="596.44" y="399.11" incLanes=":D3_13_0 D3e-D3_0 D3e-D3_1" intLanes=":D3_1_0 :D3_2_0 :D3_3_0 :D3_4_0 :D3_4_1 :D3_8_0 :D3_9_0"/>
    <junction id=":D4_12_0" type="internal" x="599.04" y="603.20" incLanes=":D4_2_0 D3-D4_0" intLanes=":D4_4_0 :D4_5_0 :D4_6_0 :D4_7_0 :D4_10_0 :D4_11_0"/>
    <junction id=":D4_13_0" type="internal" x="603.20" y="600.96" incLanes=":D4_5_0 C4-D4_0" intLanes=":D4_1_0 :D4_2_0 :D4_7_0 :D4_8_0 :D4_9_0 :D4_10_0"/>
    <junction id=":D4_14_0" type="internal" x="600.96" y="596.80" incLanes=":D4_8_0 D4n-D4_0" intLanes=":D4_0_0 :D4_1_0 :D4_4_0 :D4_5_0 :D4_10_0 :D4_11_0"/>
    <junction id=":D4_15_0" type="internal" x="596.80" y="599.04" incLanes=":D4_11_0 D4e-D4_0" intLanes=":D4_1_0 :D4_2_0 :D4_3_0 :D4_4_0 :D4_7_0 :D4_8_0"/>

    <connection from="A1-A2" to="A2-B2" fromLane="0" toLane="0" via=":A2_7_0" tl="A2" linkIndex="7" dir="r" state="o"/>
    <connection from="A1-A2" to="A2-A3" fromLane="0" toLane="0" via=":A2_8_0" tl="A2" linkIndex="8" dir="s" state="o"/>
    <connection from="A1-A2" to="A2-A2w" fromLane="0" toLane="1" via=":A2_9_0" tl="A2" linkIndex="9" dir="l" state="o"/>
    <connection from="A1-B1" to="B1-B1s" fromLane="0" toLane="0" via=":B1_11_0" tl="B1" linkIndex="11" dir="r" state="o"/>
    <connection from="A1-B1" to="B1-C1" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="s" state="o"/>
    <connection from="A1-B1" to="B1-B2" fromLane="0" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="l" state="o"/>
    <connection from="A1s-A1" to="A1-B1" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="r" state="o"/>
    <connection from="A1s-A1" to="A1-A2" fromLane="0" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="o"/>
    <connection from="A1s-A1" to="A1-A1w" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="l" state="o"/>
    <connection from="A1w-A1" to="A1-A1s" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="r" state="O"/>
    <connection from="A1w-A1" to="A1-B1" fromLane="0" toLane="0" via=":A1_10_0" tl="A1" linkIndex="10" dir="s" state="O"/>
    <connection from="A1w-A1" to="A1-A2" fromLane="0" toLane="0" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="A2-A1" to="A1-A1w" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="A2-A1" to="A1-A1s" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="o"/>
    <connection from="A2-A1" to="A1-B1" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="o"/>
    <connection from="A2-A3" to="A3-B3" fromLane="0" toLane="0" via=":A3_7_0" tl="A3" linkIndex="7" dir="r" state="o"/>
    <connection from="A2-A3" to="A3-A4" fromLane="0" toLane="0" via=":A3_8_0" tl="A3" linkIndex="8" dir="s" state="o"/>
    <connection from="A2-A3" to="A3-A3w" fromLane="0" toLane="1" via=":A3_9_0" tl="A3" linkIndex="9" dir="l" state="o"/>
    <connection from="A2-B2" to="B2-B1" fromLane="0" toLane="0" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="O"/>
    <connection from="A2-B2" to="B2-C2" fromLane="0" toLane="0" via=":B2_13_0" tl="B2" linkIndex="13" dir="s" state="O"/>
    <connection from="A2-B2" to="B2-C2" fromLane="1" toLane="1" via=":B2_13_1" tl="B2" linkIndex="14" dir="s" state="O"/>
    <connection from="A2-B2" to="B2-B3" fromLane="1" toLane="1" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="A2w-A2" to="A2-A1" fromLane="0" toLane="0" via=":A2_10_0" tl="A2" linkIndex="10" dir="r" state="O"/>
    <connection from="A2w-A2" to="A2-B2" fromLane="0" toLane="0" via=":A2_11_0" tl="A2" linkIndex="11" dir="s" state="O"/>
    <connection from="A2w-A2" to="A2-B2" fromLane="1" toLane="1" via=":A2_11_1" tl="A2" linkIndex="12" dir="s" state="O"/>
    <connection from="A2w-A2" to="A2-A3" fromLane="1" toLane="0" via=":A2_13_0" tl="A2" linkIndex="13" dir="l" state="o"/>
    <connection from="A3-A2" to="A2-A2w" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="o"/>
    <connection from="A3-A2" to="A2-A1" fromLane="0" toLane="0" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="o"/>
    <connection from="A3-A2" to="A2-B2" fromLane="0" toLane="1" via=":A2_2_0" tl="A2" linkIndex="2" dir="l" state="o"/>
    <connection from="A3-A4" to="A4-B4" fromLane="0" toLane="0" via=":A4_6_0" tl="A4" linkIndex="6" dir="r" state="o"/>
    <connection from="A3-A4" to="A4-A4n" fromLane="0" toLane="0" via=":A4_7_0" tl="A4" linkIndex="7" dir="s" state="o"/>
    <connection from="A3-A4" to="A4-A4w" fromLane="0" toLane="0" via=":A4_8_0" tl="A4" linkIndex="8" dir="l" state="o"/>
    <connection from="A3-B3" to="B3-B2" fromLane="0" toLane="0" via=":B3_12_0" tl="B3" linkIndex="12" dir="r" state="O"/>
    <connection from="A3-B3" to="B3-C3" fromLane="0" toLane="0" via=":B3_13_0" tl="B3" linkIndex="13" dir="s" state="O"/>
    <connection from="A3-B3" to="B3-C3" fromLane="1" toLane="1" via=":B3_13_1" tl="B3" linkIndex="14" dir="s" state="O"/>
    <connection from="A3-B3" to="B3-B4" fromLane="1" toLane="1" via=":B3_15_0" tl="B3" linkIndex="15" dir="l" state="o"/>
    <connection from="A3w-A3" to="A3-A2" fromLane="0" toLane="0" via=":A3_10_0" tl="A3" linkIndex="10" dir="r" state="O"/>
    <connection from="A3w-A3" to="A3-B3" fromLane="0" toLane="0" via=":A3_11_0" tl="A3" linkIndex="11" dir="s" state="O"/>
    <connection from="A3w-A3" to="A3-B3" fromLane="1" toLane="1" via=":A3_11_1" tl="A3" linkIndex="12" dir="s" state="O"/>
    <connection from="A3w-A3" to="A3-A4" fromLane="1" toLane="0" via=":A3_13_0" tl="A3" linkIndex="13" dir="l" state="o"/>
    <connection from="A4-A3" to="A3-A3w" fromLane="0" toLane="0" via=":A3_0_0" tl="A3" linkIndex="0" dir="r" state="o"/>
    <connection from="A4-A3" to="A3-A2" fromLane="0" toLane="0" via=":A3_1_0" tl="A3" linkIndex="1" dir="s" state="o"/>
    <connection from="A4-A3" to="A3-B3" fromLane="0" toLane="1" via=":A3_2_0" tl="A3" linkIndex="2" dir="l" state="o"/>
    <connection from="A4-B4" to="B4-B3" fromLane="0" toLane="0" via=":B4_11_0" tl="B4" linkIndex="11" dir="r" state="o"/>
    <connection from="A4-B4" to="B4-C4" fromLane="0" toLane="0" via=":B4_12_0" tl="B4" linkIndex="12" dir="s" state="o"/>
    <connection from="A4-B4" to="B4-B4n" fromLane="0" toLane="1" via=":B4_13_0" tl="B4" linkIndex="13" dir="l" state="o"/>
    <connection from="A4n-A4" to="A4-A4w" fromLane="0" toLane="0" via=":A4_0_0" tl="A4" linkIndex="0" dir="r" state="o"/>
    <connection from="A4n-A4" to="A4-A3" fromLane="0" toLane="0" via=":A4_1_0" tl="A4" linkIndex="1" dir="s" state="o"/>
    <connection from="A4n-A4" to="A4-B4" fromLane="0" toLane="0" via=":A4_2_0" tl="A4" linkIndex="2" dir="l" state="o"/>
    <connection from="A4w-A4" to="A4-A3" fromLane="0" toLane="0" via=":A4_9_0" tl="A4" linkIndex="9" dir="r" state="O"/>
    <connection from="A4w-A4" to="A4-B4" fromLane="0" toLane="0" via=":A4_10_0" tl="A4" linkIndex="10" dir="s" state="O"/>
    <connection from="A4w-A4" to="A4-A4n" fromLane="0" toLane="0" via=":A4_11_0" tl="A4" linkIndex="11" dir="l" state="o"/>
    <connection from="B1-A1" to="A1-A2" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="r" state="O"/>
    <connection from="B1-A1" to="A1-A1w" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="s" state="O"/>
    <connection from="B1-A1" to="A1-A1s" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B1-B2" to="B2-C2" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="o"/>
    <connection from="B1-B2" to="B2-B3" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="o"/>
    <connection from="B1-B2" to="B2-B3" fromLane="1" toLane="1" via=":B2_9_1" tl="B2" linkIndex="10" dir="s" state="o"/>
    <connection from="B1-B2" to="B2-A2" fromLane="1" toLane="1" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B1-C1" to="C1-C1s" fromLane="0" toLane="0" via=":C1_11_0" tl="C1" linkIndex="11" dir="r" state="o"/>
    <connection from="B1-C1" to="C1-D1" fromLane="0" toLane="0" via=":C1_12_0" tl="C1" linkIndex="12" dir="s" state="o"/>
    <connection from="B1-C1" to="C1-C2" fromLane="0" toLane="1" via=":C1_13_0" tl="C1" linkIndex="13" dir="l" state="o"/>
    <connection from="B1s-B1" to="B1-C1" fromLane="0" toLane="0" via=":B1_7_0" tl="B1" linkIndex="7" dir="r" state="O"/>
    <connection from="B1s-B1" to="B1-B2" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="s" state="O"/>
    <connection from="B1s-B1" to="B1-B2" fromLane="1" toLane="1" via=":B1_8_1" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="B1s-B1" to="B1-A1" fromLane="1" toLane="0" via=":B1_10_0" tl="B1" linkIndex="10" dir="l" state="o"/>
    <connection from="B2-A2" to="A2-A3" fromLane="0" toLane="0" via=":A2_3_0" tl="A2" linkIndex="3" dir="r" state="O"/>
    <connection from="B2-A2" to="A2-A2w" fromLane="0" toLane="0" via=":A2_4_0" tl="A2" linkIndex="4" dir="s" state="O"/>
    <connection from="B2-A2" to="A2-A2w" fromLane="1" toLane="1" via=":A2_4_1" tl="A2" linkIndex="5" dir="s" state="O"/>
    <connection from="B2-A2" to="A2-A1" fromLane="1" toLane="0" via=":A2_6_0" tl="A2" linkIndex="6" dir="l" state="o"/>
    <connection from="B2-B1" to="B1-A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2-B1" to="B1-B1s" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2-B1" to="B1-B1s" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2-B1" to="B1-C1" fromLane="1" toLane="0" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2-B3" to="B3-C3" fromLane="0" toLane="0" via=":B3_8_0" tl="B3" linkIndex="8" dir="r" state="o"/>
    <connection from="B2-B3" to="B3-B4" fromLane="0" toLane="0" via=":B3_9_0" tl="B3" linkIndex="9" dir="s" state="o"/>
    <connection from="B2-B3" to="B3-B4" fromLane="1" toLane="1" via=":B3_9_1" tl="B3" linkIndex="10" dir="s" state="o"/>
    <connection from="B2-B3" to="B3-A3" fromLane="1" toLane="1" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="B2-C2" to="C2-C1" fromLane="0" toLane="0" via=":C2_12_0" tl="C2" linkIndex="12" dir="r" state="O"/>
    <connection from="B2-C2" to="C2-D2" fromLane="0" toLane="0" via=":C2_13_0" tl="C2" linkIndex="13" dir="s" state="O"/>
    <connection from="B2-C2" to="C2-D2" fromLane="1" toLane="1" via=":C2_13_1" tl="C2" linkIndex="14" dir="s" state="O"/>
    <connection from="B2-C2" to="C2-C3" fromLane="1" toLane="1" via=":C2_15_0" tl="C2" linkIndex="15" dir="l" state="o"/>
    <connection from="B3-A3" to="A3-A4" fromLane="0" toLane="0" via=":A3_3_0" tl="A3" linkIndex="3" dir="r" state="O"/>
    <connection from="B3-A3" to="A3-A3w" fromLane="0" toLane="0" via=":A3_4_0" tl="A3" linkIndex="4" dir="s" state="O"/>
    <connection from="B3-A3" to="A3-A3w" fromLane="1" toLane="1" via=":A3_4_1" tl="A3" linkIndex="5" dir="s" state="O"/>
    <connection from="B3-A3" to="A3-A2" fromLane="1" toLane="0" via=":A3_6_0" tl="A3" linkIndex="6" dir="l" state="o"/>
    <connection from="B3-B2" to="B2-A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="o"/>
    <connection from="B3-B2" to="B2-B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="o"/>
    <connection from="B3-B2" to="B2-B1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="o"/>
    <connection from="B3-B2" to="B2-C2" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="B3-B4" to="B4-C4" fromLane="0" toLane="0" via=":B4_7_0" tl="B4" linkIndex="7" dir="r" state="O"/>
    <connection from="B3-B4" to="B4-B4n" fromLane="0" toLane="0" via=":B4_8_0" tl="B4" linkIndex="8" dir="s" state="O"/>
    <connection from="B3-B4" to="B4-B4n" fromLane="1" toLane="1" via=":B4_8_1" tl="B4" linkIndex="9" dir="s" state="O"/>
    <connection from="B3-B4" to="B4-A4" fromLane="1" toLane="0" via=":B4_10_0" tl="B4" linkIndex="10" dir="l" state="o"/>
    <connection from="B3-C3" to="C3-C2" fromLane="0" toLane="0" via=":C3_12_0" tl="C3" linkIndex="12" dir="r" state="O"/>
    <connection from="B3-C3" to="C3-D3" fromLane="0" toLane="0" via=":C3_13_0" tl="C3" linkIndex="13" dir="s" state="O"/>
    <connection from="B3-C3" to="C3-D3" fromLane="1" toLane="1" via=":C3_13_1" tl="C3" linkIndex="14" dir="s" state="O"/>
    <connection from="B3-C3" to="C3-C4" fromLane="1" toLane="1" via=":C3_15_0" tl="C3" linkIndex="15" dir="l" state="o"/>
    <connection from="B4-A4" to="A4-A4n" fromLane="0" toLane="0" via=":A4_3_0" tl="A4" linkIndex="3" dir="r" state="O"/>
    <connection from="B4-A4" to="A4-A4w" fromLane="0" toLane="0" via=":A4_4_0" tl="A4" linkIndex="4" dir="s" state="O"/>
    <connection from="B4-A4" to="A4-A3" fromLane="0" toLane="0" via=":A4_5_0" tl="A4" linkIndex="5" dir="l" state="o"/>
    <connection from="B4-B3" to="B3-A3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="o"/>
    <connection from="B4-B3" to="B3-B2" fromLane="0" toLane="0" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="o"/>
    <connection from="B4-B3" to="B3-B2" fromLane="1" toLane="1" via=":B3_1_1" tl="B3" linkIndex="2" dir="s" state="o"/>
    <connection from="B4-B3" to="B3-C3" fromLane="1" toLane="1" via=":B3_3_0" tl="B3" linkIndex="3" dir="l" state="o"/>
    <connection from="B4-C4" to="C4-C3" fromLane="0" toLane="0" via=":C4_11_0" tl="C4" linkIndex="11" dir="r" state="o"/>
    <connection from="B4-C4" to="C4-D4" fromLane="0" toLane="0" via=":C4_12_0" tl="C4" linkIndex="12" dir="s" state="o"/>
    <connection from="B4-C4" to="C4-C4n" fromLane="0" toLane="1" via=":C4_13_0" tl="C4" linkIndex="13" dir="l" state="o"/>
    <connection from="B4n-B4" to="B4-A4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="O"/>
    <connection from="B4n-B4" to="B4-B3" fromLane="0" toLane="0" via=":B4_1_0" tl="B4" linkIndex="1" dir="s" state="O"/>
    <connection from="B4n-B4" to="B4-B3" fromLane="1" toLane="1" via=":B4_1_1" tl="B4" linkIndex="2" dir="s" state="O"/>
    <connection from="B4n-B4" to="B4-C4" fromLane="1" toLane="0" via=":B4_3_0" tl="B4" linkIndex="3" dir="l" state="o"/>
    <connection from="C1-B1" to="B1-B2" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1-B1" to="B1-A1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1-B1" to="B1-B1s" fromLane="0" toLane="1" via=":B1_6_0" tl="B1" linkIndex="6" dir="l" state="o"/>
    <connection from="C1-C2" to="C2-D2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="o"/>
    <connection from="C1-C2" to="C2-C3" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="s" state="o"/>
    <connection from="C1-C2" to="C2-C3" fromLane="1" toLane="1" via=":C2_9_1" tl="C2" linkIndex="10" dir="s" state="o"/>
    <connection from="C1-C2" to="C2-B2" fromLane="1" toLane="1" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="C1-D1" to="D1-D1s" fromLane="0" toLane="0" via=":D1_9_0" tl="D1" linkIndex="9" dir="r" state="O"/>
    <connection from="C1-D1" to="D1-D1e" fromLane="0" toLane="0" via=":D1_10_0" tl="D1" linkIndex="10" dir="s" state="O"/>
    <connection from="C1-D1" to="D1-D2" fromLane="0" toLane="0" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="C1s-C1" to="C1-D1" fromLane="0" toLane="0" via=":C1_7_0" tl="C1" linkIndex="7" dir="r" state="O"/>
    <connection from="C1s-C1" to="C1-C2" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="s" state="O"/>
    <connection from="C1s-C1" to="C1-C2" fromLane="1" toLane="1" via=":C1_8_1" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="C1s-C1" to="C1-B1" fromLane="1" toLane="0" via=":C1_10_0" tl="C1" linkIndex="10" dir="l" state="o"/>
    <connection from="C2-B2" to="B2-B3" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="O"/>
    <connection from="C2-B2" to="B2-A2" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="O"/>
    <connection from="C2-B2" to="B2-A2" fromLane="1" toLane="1" via=":B2_5_1" tl="B2" linkIndex="6" dir="s" state="O"/>
    <connection from="C2-B2" to="B2-B1" fromLane="1" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="C2-C1" to="C1-B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2-C1" to="C1-C1s" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2-C1" to="C1-C1s" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="C2-C1" to="C1-D1" fromLane="1" toLane="0" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2-C3" to="C3-D3" fromLane="0" toLane="0" via=":C3_8_0" tl="C3" linkIndex="8" dir="r" state="o"/>
    <connection from="C2-C3" to="C3-C4" fromLane="0" toLane="0" via=":C3_9_0" tl="C3" linkIndex="9" dir="s" state="o"/>
    <connection from="C2-C3" to="C3-C4" fromLane="1" toLane="1" via=":C3_9_1" tl="C3" linkIndex="10" dir="s" state="o"/>
    <connection from="C2-C3" to="C3-B3" fromLane="1" toLane="1" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="C2-D2" to="D2-D1" fromLane="0" toLane="0" via=":D2_10_0" tl="D2" linkIndex="10" dir="r" state="O"/>
    <connection from="C2-D2" to="D2-D2e" fromLane="0" toLane="0" via=":D2_11_0" tl="D2" linkIndex="11" dir="s" state="O"/>
    <connection from="C2-D2" to="D2-D2e" fromLane="1" toLane="1" via=":D2_11_1" tl="D2" linkIndex="12" dir="s" state="O"/>
    <connection from="C2-D2" to="D2-D3" fromLane="1" toLane="0" via=":D2_13_0" tl="D2" linkIndex="13" dir="l" state="o"/>
    <connection from="C3-B3" to="B3-B4" fromLane="0" toLane="0" via=":B3_4_0" tl="B3" linkIndex="4" dir="r" state="O"/>
    <connection from="C3-B3" to="B3-A3" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="s" state="O"/>
    <connection from="C3-B3" to="B3-A3" fromLane="1" toLane="1" via=":B3_5_1" tl="B3" linkIndex="6" dir="s" state="O"/>
    <connection from="C3-B3" to="B3-B2" fromLane="1" toLane="1" via=":B3_7_0" tl="B3" linkIndex="7" dir="l" state="o"/>
    <connection from="C3-C2" to="C2-B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="o"/>
    <connection from="C3-C2" to="C2-C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="o"/>
    <connection from="C3-C2" to="C2-C1" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="o"/>
    <connection from="C3-C2" to="C2-D2" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="C3-C4" to="C4-D4" fromLane="0" toLane="0" via=":C4_7_0" tl="C4" linkIndex="7" dir="r" state="O"/>
    <connection from="C3-C4" to="C4-C4n" fromLane="0" toLane="0" via=":C4_8_0" tl="C4" linkIndex="8" dir="s" state="O"/>
    <connection from="C3-C4" to="C4-C4n" fromLane="1" toLane="1" via=":C4_8_1" tl="C4" linkIndex="9" dir="s" state="O"/>
    <connection from="C3-C4" to="C4-B4" fromLane="1" toLane="0" via=":C4_10_0" tl="C4" linkIndex="10" dir="l" state="o"/>
    <connection from="C3-D3" to="D3-D2" fromLane="0" toLane="0" via=":D3_10_0" tl="D3" linkIndex="10" dir="r" state="O"/>
    <connection from="C3-D3" to="D3-D3e" fromLane="0" toLane="0" via=":D3_11_0" tl="D3" linkIndex="11" dir="s" state="O"/>
    <connection from="C3-D3" to="D3-D3e" fromLane="1" toLane="1" via=":D3_11_1" tl="D3" linkIndex="12" dir="s" state="O"/>
    <connection from="C3-D3" to="D3-D4" fromLane="1" toLane="0" via=":D3_13_0" tl="D3" linkIndex="13" dir="l" state="o"/>
    <connection from="C4-B4" to="B4-B4n" fromLane="0" toLane="0" via=":B4_4_0" tl="B4" linkIndex="4" dir="r" state="o"/>
    <connection from="C4-B4" to="B4-A4" fromLane="0" toLane="0" via=":B4_5_0" tl="B4" linkIndex="5" dir="s" state="o"/>
    <connection from="C4-B4" to="B4-B3" fromLane="0" toLane="1" via=":B4_6_0" tl="B4" linkIndex="6" dir="l" state="o"/>
    <connection from="C4-C3" to="C3-B3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="o"/>
    <connection from="C4-C3" to="C3-C2" fromLane="0" toLane="0" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="o"/>
    <connection from="C4-C3" to="C3-C2" fromLane="1" toLane="1" via=":C3_1_1" tl="C3" linkIndex="2" dir="s" state="o"/>
    <connection from="C4-C3" to="C3-D3" fromLane="1" toLane="1" via=":C3_3_0" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="C4-D4" to="D4-D3" fromLane="0" toLane="0" via=":D4_9_0" tl="D4" linkIndex="9" dir="r" state="O"/>
    <connection from="C4-D4" to="D4-D4e" fromLane="0" toLane="0" via=":D4_10_0" tl="D4" linkIndex="10" dir="s" state="O"/>
    <connection from="C4-D4" to="D4-D4n" fromLane="0" toLane="0" via=":D4_11_0" tl="D4" linkIndex="11" dir="l" state="o"/>
    <connection from="C4n-C4" to="C4-B4" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="O"/>
    <connection from="C4n-C4" to="C4-C3" fromLane="0" toLane="0" via=":C4_1_0" tl="C4" linkIndex="1" dir="s" state="O"/>
    <connection from="C4n-C4" to="C4-C3" fromLane="1" toLane="1" via=":C4_1_1" tl="C4" linkIndex="2" dir="s" state="O"/>
    <connection from="C4n-C4" to="C4-D4" fromLane="1" toLane="0" via=":C4_3_0" tl="C4" linkIndex="3" dir="l" state="o"/>
    <connection from="D1-C1" to="C1-C2" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1-C1" to="C1-B1" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1-C1" to="C1-C1s" fromLane="0" toLane="1" via=":C1_6_0" tl="C1" linkIndex="6" dir="l" state="o"/>
    <connection from="D1-D2" to="D2-D2e" fromLane="0" toLane="0" via=":D2_7_0" tl="D2" linkIndex="7" dir="r" state="o"/>
    <connection from="D1-D2" to="D2-D3" fromLane="0" toLane="0" via=":D2_8_0" tl="D2" linkIndex="8" dir="s" state="o"/>
    <connection from="D1-D2" to="D2-C2" fromLane="0" toLane="1" via=":D2_9_0" tl="D2" linkIndex="9" dir="l" state="o"/>
    <connection from="D1e-D1" to="D1-D2" fromLane="0" toLane="0" via=":D1_3_0" tl="D1" linkIndex="3" dir="r" state="O"/>
    <connection from="D1e-D1" to="D1-C1" fromLane="0" toLane="0" via=":D1_4_0" tl="D1" linkIndex="4" dir="s" state="O"/>
    <connection from="D1e-D1" to="D1-D1s" fromLane="0" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="l" state="o"/>
    <connection from="D1s-D1" to="D1-D1e" fromLane="0" toLane="0" via=":D1_6_0" tl="D1" linkIndex="6" dir="r" state="o"/>
    <connection from="D1s-D1" to="D1-D2" fromLane="0" toLane="0" via=":D1_7_0" tl="D1" linkIndex="7" dir="s" state="o"/>
    <connection from="D1s-D1" to="D1-C1" fromLane="0" toLane="0" via=":D1_8_0" tl="D1" linkIndex="8" dir="l" state="o"/>
    <connection from="D2-C2" to="C2-C3" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="O"/>
    <connection from="D2-C2" to="C2-B2" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="s" state="O"/>
    <connection from="D2-C2" to="C2-B2" fromLane="1" toLane="1" via=":C2_5_1" tl="C2" linkIndex="6" dir="s" state="O"/>
    <connection from="D2-C2" to="C2-C1" fromLane="1" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="D2-D1" to="D1-C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="o"/>
    <connection from="D2-D1" to="D1-D1s" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="o"/>
    <connection from="D2-D1" to="D1-D1e" fromLane="0" toLane="0" via=":D1_2_0" tl="D1" linkIndex="2" dir="l" state="o"/>
    <connection from="D2-D3" to="D3-D3e" fromLane="0" toLane="0" via=":D3_7_0" tl="D3" linkIndex="7" dir="r" state="o"/>
    <connection from="D2-D3" to="D3-D4" fromLane="0" toLane="0" via=":D3_8_0" tl="D3" linkIndex="8" dir="s" state="o"/>
    <connection from="D2-D3" to="D3-C3" fromLane="0" toLane="1" via=":D3_9_0" tl="D3" linkIndex="9" dir="l" state="o"/>
    <connection from="D2e-D2" to="D2-D3" fromLane="0" toLane="0" via=":D2_3_0" tl="D2" linkIndex="3" dir="r" state="O"/>
    <connection from="D2e-D2" to="D2-C2" fromLane="0" toLane="0" via=":D2_4_0" tl="D2" linkIndex="4" dir="s" state="O"/>
    <connection from="D2e-D2" to="D2-C2" fromLane="1" toLane="1" via=":D2_4_1" tl="D2" linkIndex="5" dir="s" state="O"/>
    <connection from="D2e-D2" to="D2-D1" fromLane="1" toLane="0" via=":D2_6_0" tl="D2" linkIndex="6" dir="l" state="o"/>
    <connection from="D3-C3" to="C3-C4" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="r" state="O"/>
    <connection from="D3-C3" to="C3-B3" fromLane="0" toLane="0" via=":C3_5_0" tl="C3" linkIndex="5" dir="s" state="O"/>
    <connection from="D3-C3" to="C3-B3" fromLane="1" toLane="1" via=":C3_5_1" tl="C3" linkIndex="6" dir="s" state="O"/>
    <connection from="D3-C3" to="C3-C2" fromLane="1" toLane="1" via=":C3_7_0" tl="C3" linkIndex="7" dir="l" state="o"/>
    <connection from="D3-D2" to="D2-C2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="o"/>
    <connection from="D3-D2" to="D2-D1" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="o"/>
    <connection from="D3-D2" to="D2-D2e" fromLane="0" toLane="1" via=":D2_2_0" tl="D2" linkIndex="2" dir="l" state="o"/>
    <connection from="D3-D4" to="D4-D4e" fromLane="0" toLane="0" via=":D4_6_0" tl="D4" linkIndex="6" dir="r" state="o"/>
    <connection from="D3-D4" to="D4-D4n" fromLane="0" toLane="0" via=":D4_7_0" tl="D4" linkIndex="7" dir="s" state="o"/>
    <connection from="D3-D4" to="D4-C4" fromLane="0" toLane="0" via=":D4_8_0" tl="D4" linkIndex="8" dir="l" state="o"/>
    <connection from="D3e-D3" to="D3-D4" fromLane="0" toLane="0" via=":D3_3_0" tl="D3" linkIndex="3" dir="r" state="O"/>
    <connection from="D3e-D3" to="D3-C3" fromLane="0" toLane="0" via=":D3_4_0" tl="D3" linkIndex="4" dir="s" state="O"/>
    <connection from="D3e-D3" to="D3-C3" fromLane="1" toLane="1" via=":D3_4_1" tl="D3" linkIndex="5" dir="s" state="O"/>
    <connection from="D3e-D3" to="D3-D2" fromLane="1" toLane="0" via=":D3_6_0" tl="D3" linkIndex="6" dir="l" state="o"/>
    <connection from="D4-C4" to="C4-C4n" fromLane="0" toLane="0" via=":C4_4_0" tl="C4" linkIndex="4" dir="r" state="o"/>
    <connection from="D4-C4" to="C4-B4" fromLane="0" toLane="0" via=":C4_5_0" tl="C4" linkIndex="5" dir="s" state="o"/>
    <connection from="D4-C4" to="C4-C3" fromLane="0" toLane="1" via=":C4_6_0" tl="C4" linkIndex="6" dir="l" state="o"/>
    <connection from="D4-D3" to="D3-C3" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="o"/>
    <connection from="D4-D3" to="D3-D2" fromLane="0" toLane="0" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="o"/>
    <connection from="D4-D3" to="D3-D3e" fromLane="0" toLane="1" via=":D3_2_0" tl="D3" linkIndex="2" dir="l" state="o"/>
    <connection from="D4e-D4" to="D4-D4n" fromLane="0" toLane="0" via=":D4_3_0" tl="D4" linkIndex="3" dir="r" state="O"/>
    <connection from="D4e-D4" to="D4-C4" fromLane="0" toLane="0" via=":D4_4_0" tl="D4" linkIndex="4" dir="s" state="O"/>
    <connection from="D4e-D4" to="D4-D3" fromLane="0" toLane="0" via=":D4_5_0" tl="D4" linkIndex="5" dir="l" state="o"/>
    <connection from="D4n-D4" to="D4-C4" fromLane="0" toLane="0" via=":D4_0_0" tl="D4" linkIndex="0" dir="r" state="o"/>
    <connection from="D4n-D4" to="D4-D3" fromLane="0" toLane="0" via=":D4_1_0" tl="D4" linkIndex="1" dir="s" state="o"/>
    <connection from="D4n-D4" to="D4-D4e" fromLane="0" toLane="0" via=":D4_2_0" tl="D4" linkIndex="2" dir="l" state="o"/>

    <connection from=":A1_0" to="A1-A1w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1-A1s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_2" to="A1-B1" fromLane="0" toLane="0" via=":A1_12_0" dir="l" state="m"/>
    <connection from=":A1_12" to="A1-B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_3" to="A1-A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_4" to="A1-A1w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1-A1s" fromLane="0" toLane="0" via=":A1_13_0" dir="l" state="m"/>
    <connection from=":A1_13" to="A1-A1s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_6" to="A1-B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1-A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_8" to="A1-A1w" fromLane="0" toLane="0" via=":A1_14_0" dir="l" state="m"/>
    <connection from=":A1_14" to="A1-A1w" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_9" to="A1-A1s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_10" to="A1-B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_11" to="A1-A2" fromLane="0" toLane="0" via=":A1_15_0" dir="l" state="m"/>
    <connection from=":A1_15" to="A1-A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_0" to="A2-A2w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2-A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_2" to="A2-B2" fromLane="0" toLane="1" via=":A2_14_0" dir="l" state="m"/>
    <connection from=":A2_14" to="A2-B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_3" to="A2-A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_4" to="A2-A2w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_4" to="A2-A2w" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_6" to="A2-A1" fromLane="0" toLane="0" via=":A2_15_0" dir="l" state="m"/>
    <connection from=":A2_15" to="A2-A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_7" to="A2-B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_8" to="A2-A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_9" to="A2-A2w" fromLane="0" toLane="1" via=":A2_16_0" dir="l" state="m"/>
    <connection from=":A2_16" to="A2-A2w" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_10" to="A2-A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_11" to="A2-B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_11" to="A2-B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_13" to="A2-A3" fromLane="0" toLane="0" via=":A2_17_0" dir="l" state="m"/>
    <connection from=":A2_17" to="A2-A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_0" to="A3-A3w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_1" to="A3-A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_2" to="A3-B3" fromLane="0" toLane="1" via=":A3_14_0" dir="l" state="m"/>
    <connection from=":A3_14" to="A3-B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_3" to="A3-A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_4" to="A3-A3w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_4" to="A3-A3w" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_6" to="A3-A2" fromLane="0" toLane="0" via=":A3_15_0" dir="l" state="m"/>
    <connection from=":A3_15" to="A3-A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_7" to="A3-B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_8" to="A3-A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_9" to="A3-A3w" fromLane="0" toLane="1" via=":A3_16_0" dir="l" state="m"/>
    <connection from=":A3_16" to="A3-A3w" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_10" to="A3-A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_11" to="A3-B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_11" to="A3-B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_13" to="A3-A4" fromLane="0" toLane="0" via=":A3_17_0" dir="l" state="m"/>
    <connection from=":A3_17" to="A3-A4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_0" to="A4-A4w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_1" to="A4-A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_2" to="A4-B4" fromLane="0" toLane="0" via=":A4_12_0" dir="l" state="m"/>
    <connection from=":A4_12" to="A4-B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_3" to="A4-A4n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_4" to="A4-A4w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_5" to="A4-A3" fromLane="0" toLane="0" via=":A4_13_0" dir="l" state="m"/>
    <connection from=":A4_13" to="A4-A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_6" to="A4-B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_7" to="A4-A4n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_8" to="A4-A4w" fromLane="0" toLane="0" via=":A4_14_0" dir="l" state="m"/>
    <connection from=":A4_14" to="A4-A4w" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_9" to="A4-A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_10" to="A4-B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_11" to="A4-A4n" fromLane="0" toLane="0" via=":A4_15_0" dir="l" state="m"/>
    <connection from=":A4_15" to="A4-A4n" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_0" to="B1-A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1-B1s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1-B1s" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1-C1" fromLane="0" toLane="0" via=":B1_14_0" dir="l" state="m"/>
    <connection from=":B1_14" to="B1-C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_4" to="B1-B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1-A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_6" to="B1-B1s" fromLane="0" toLane="1" via=":B1_15_0" dir="l" state="m"/>
    <connection from=":B1_15" to="B1-B1s" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_7" to="B1-C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_8" to="B1-B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_8" to="B1-B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_10" to="B1-A1" fromLane="0" toLane="0" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1-A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_11" to="B1-B1s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_12" to="B1-C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1-B2" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1-B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2-A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2-B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2-B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2-C2" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2-C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2-B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2-A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2-A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_7" to="B2-B1" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2-B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_8" to="B2-C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2-B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_9" to="B2-B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2-A2" fromLane="0" toLane="1" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2-A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_12" to="B2-B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2-C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_13" to="B2-C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_15" to="B2-B3" fromLane="0" toLane="1" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2-B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3-A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3-B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_1" to="B3-B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_3" to="B3-C3" fromLane="0" toLane="1" via=":B3_16_0" dir="l" state="m"/>
    <connection from=":B3_16" to="B3-C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3-B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3-A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3-A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_7" to="B3-B2" fromLane="0" toLane="1" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3-B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_8" to="B3-C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_9" to="B3-B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_9" to="B3-B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_11" to="B3-A3" fromLane="0" toLane="1" via=":B3_18_0" dir="l" state="m"/>
    <connection from=":B3_18" to="B3-A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_12" to="B3-B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_13" to="B3-C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_13" to="B3-C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_15" to="B3-B4" fromLane="0" toLane="1" via=":B3_19_0" dir="l" state="m"/>
    <connection from=":B3_19" to="B3-B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_0" to="B4-A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4-B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_1" to="B4-B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_3" to="B4-C4" fromLane="0" toLane="0" via=":B4_14_0" dir="l" state="m"/>
    <connection from=":B4_14" to="B4-C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_4" to="B4-B4n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_5" to="B4-A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_6" to="B4-B3" fromLane="0" toLane="1" via=":B4_15_0" dir="l" state="m"/>
    <connection from=":B4_15" to="B4-B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_7" to="B4-C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_8" to="B4-B4n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_8" to="B4-B4n" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_10" to="B4-A4" fromLane="0" toLane="0" via=":B4_16_0" dir="l" state="m"/>
    <connection from=":B4_16" to="B4-A4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_11" to="B4-B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_12" to="B4-C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_13" to="B4-B4n" fromLane="0" toLane="1" via=":B4_17_0" dir="l" state="m"/>
    <connection from=":B4_17" to="B4-B4n" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1-B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1-C1s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1-C1s" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1-D1" fromLane="0" toLane="0" via=":C1_14_0" dir="l" state="m"/>
    <connection from=":C1_14" to="C1-D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_4" to="C1-C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1-B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_6" to="C1-C1s" fromLane="0" toLane="1" via=":C1_15_0" dir="l" state="m"/>
    <connection from=":C1_15" to="C1-C1s" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_7" to="C1-D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_8" to="C1-C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_8" to="C1-C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_10" to="C1-B1" fromLane="0" toLane="0" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1-B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_11" to="C1-C1s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_12" to="C1-D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_13" to="C1-C2" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1-C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2-B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2-C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2-C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2-D2" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2-D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2-C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2-B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2-B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_7" to="C2-C1" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2-C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_8" to="C2-D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2-C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_9" to="C2-C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2-B2" fromLane="0" toLane="1" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2-B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_12" to="C2-C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2-D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_13" to="C2-D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_15" to="C2-C3" fromLane="0" toLane="1" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2-C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3-B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3-C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_1" to="C3-C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_3" to="C3-D3" fromLane="0" toLane="1" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3-D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_4" to="C3-C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_5" to="C3-B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_5" to="C3-B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_7" to="C3-C2" fromLane="0" toLane="1" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3-C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_8" to="C3-D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_9" to="C3-C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_9" to="C3-C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_11" to="C3-B3" fromLane="0" toLane="1" via=":C3_18_0" dir="l" state="m"/>
    <connection from=":C3_18" to="C3-B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_12" to="C3-C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_13" to="C3-D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_13" to="C3-D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_15" to="C3-C4" fromLane="0" toLane="1" via=":C3_19_0" dir="l" state="m"/>
    <connection from=":C3_19" to="C3-C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_0" to="C4-B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4-C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_1" to="C4-C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_3" to="C4-D4" fromLane="0" toLane="0" via=":C4_14_0" dir="l" state="m"/>
    <connection from=":C4_14" to="C4-D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_4" to="C4-C4n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_5" to="C4-B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_6" to="C4-C3" fromLane="0" toLane="1" via=":C4_15_0" dir="l" state="m"/>
    <connection from=":C4_15" to="C4-C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_7" to="C4-D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_8" to="C4-C4n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_8" to="C4-C4n" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_10" to="C4-B4" fromLane="0" toLane="0" via=":C4_16_0" dir="l" state="m"/>
    <connection from=":C4_16" to="C4-B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_11" to="C4-C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_12" to="C4-D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_13" to="C4-C4n" fromLane="0" toLane="1" via=":C4_17_0" dir="l" state="m"/>
    <connection from=":C4_17" to="C4-C4n" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1-C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1-D1s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_2" to="D1-D1e" fromLane="0" toLane="0" via=":D1_12_0" dir="l" state="m"/>
    <connection from=":D1_12" to="D1-D1e" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_3" to="D1-D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_4" to="D1-C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1-D1s" fromLane="0" toLane="0" via=":D1_13_0" dir="l" state="m"/>
    <connection from=":D1_13" to="D1-D1s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_6" to="D1-D1e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_7" to="D1-D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_8" to="D1-C1" fromLane="0" toLane="0" via=":D1_14_0" dir="l" state="m"/>
    <connection from=":D1_14" to="D1-C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_9" to="D1-D1s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_10" to="D1-D1e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_11" to="D1-D2" fromLane="0" toLane="0" via=":D1_15_0" dir="l" state="m"/>
    <connection from=":D1_15" to="D1-D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_0" to="D2-C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2-D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_2" to="D2-D2e" fromLane="0" toLane="1" via=":D2_14_0" dir="l" state="m"/>
    <connection from=":D2_14" to="D2-D2e" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_3" to="D2-D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_4" to="D2-C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_4" to="D2-C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_6" to="D2-D1" fromLane="0" toLane="0" via=":D2_15_0" dir="l" state="m"/>
    <connection from=":D2_15" to="D2-D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_7" to="D2-D2e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_8" to="D2-D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_9" to="D2-C2" fromLane="0" toLane="1" via=":D2_16_0" dir="l" state="m"/>
    <connection from=":D2_16" to="D2-C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_10" to="D2-D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_11" to="D2-D2e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_11" to="D2-D2e" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_13" to="D2-D3" fromLane="0" toLane="0" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2-D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_0" to="D3-C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3-D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_2" to="D3-D3e" fromLane="0" toLane="1" via=":D3_14_0" dir="l" state="m"/>
    <connection from=":D3_14" to="D3-D3e" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_3" to="D3-D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_4" to="D3-C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_4" to="D3-C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_6" to="D3-D2" fromLane="0" toLane="0" via=":D3_15_0" dir="l" state="m"/>
    <connection from=":D3_15" to="D3-D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_7" to="D3-D3e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_8" to="D3-D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_9" to="D3-C3" fromLane="0" toLane="1" via=":D3_16_0" dir="l" state="m"/>
    <connection from=":D3_16" to="D3-C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_10" to="D3-D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_11" to="D3-D3e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_11" to="D3-D3e" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_13" to="D3-D4" fromLane="0" toLane="0" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3-D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_0" to="D4-C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4-D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_2" to="D4-D4e" fromLane="0" toLane="0" via=":D4_12_0" dir="l" state="m"/>
    <connection from=":D4_12" to="D4-D4e" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_3" to="D4-D4n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_4" to="D4-C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_5" to="D4-D3" fromLane="0" toLane="0" via=":D4_13_0" dir="l" state="m"/>
    <connection from=":D4_13" to="D4-D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_6" to="D4-D4e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_7" to="D4-D4n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_8" to="D4-C4" fromLane="0" toLane="0" via=":D4_14_0" dir="l" state="m"/>
    <connection from=":D4_14" to="D4-C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_9" to="D4-D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_10" to="D4-D4e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_11" to="D4-D4n" fromLane="0" toLane="0" via=":D4_15_0" dir="l" state="m"/>
    <connection from=":D4_15" to="D4-D4n" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
