<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T09:32:14.503876+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="grid.nod.xml"/>
        <edge-files value="grid.edg.xml"/>
    </input>

    <output>
        <output-file value="grid.priority.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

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

    <location netOffset="0.00,0.00" convBoundary="-200.00,-200.00,400.00,400.00" origBoundary="-200.00,-200.00,400.00,400.00" projParameter="!"/>

    <edge id=":A_0" function="internal">
        <lane id=":A_0_0" index="0" speed="6.51" length="9.03" shape="-1.60,7.20 -1.95,4.75 -3.00,3.00 -4.75,1.95 -7.20,1.60"/>
    </edge>
    <edge id=":A_1" function="internal">
        <lane id=":A_1_0" index="0" speed="13.89" length="14.40" shape="-1.60,7.20 -1.60,-7.20"/>
    </edge>
    <edge id=":A_2" function="internal">
        <lane id=":A_2_0" index="0" speed="8.00" length="14.19" shape="-1.60,7.20 -1.05,3.35 0.60,0.60 3.35,-1.05 7.20,-1.60"/>
    </edge>
    <edge id=":A_3" function="internal">
        <lane id=":A_3_0" index="0" speed="6.51" length="9.03" shape="7.20,1.60 4.75,1.95 3.00,3.00 1.95,4.75 1.60,7.20"/>
    </edge>
    <edge id=":A_4" function="internal">
        <lane id=":A_4_0" index="0" speed="13.89" length="14.40" shape="7.20,1.60 -7.20,1.60"/>
    </edge>
    <edge id=":A_5" function="internal">
        <lane id=":A_5_0" index="0" speed="8.00" length="4.07" shape="7.20,1.60 3.35,1.05 3.20,0.96"/>
    </edge>
    <edge id=":A_12" function="internal">
        <lane id=":A_12_0" index="0" speed="8.00" length="10.13" shape="3.20,0.96 0.60,-0.60 -1.05,-3.35 -1.60,-7.20"/>
    </edge>
    <edge id=":A_6" function="internal">
        <lane id=":A_6_0" index="0" speed="6.51" length="9.03" shape="1.60,-7.20 1.95,-4.75 3.00,-3.00 4.75,-1.95 7.20,-1.60"/>
    </edge>
    <edge id=":A_7" function="internal">
        <lane id=":A_7_0" index="0" speed="13.89" length="14.40" shape="1.60,-7.20 1.60,7.20"/>
    </edge>
    <edge id=":A_8" function="internal">
        <lane id=":A_8_0" index="0" speed="8.00" length="14.19" shape="1.60,-7.20 1.05,-3.35 -0.60,-0.60 -3.35,1.05 -7.20,1.60"/>
    </edge>
    <edge id=":A_9" function="internal">
        <lane id=":A_9_0" index="0" speed="6.51" length="9.03" shape="-7.20,-1.60 -4.75,-1.95 -3.00,-3.00 -1.95,-4.75 -1.60,-7.20"/>
    </edge>
    <edge id=":A_10" function="internal">
        <lane id=":A_10_0" index="0" speed="13.89" length="14.40" shape="-7.20,-1.60 7.20,-1.60"/>
    </edge>
    <edge id=":A_11" function="internal">
        <lane id=":A_11_0" index="0" speed="8.00" length="4.07" shape="-7.20,-1.60 -3.35,-1.05 -3.20,-0.96"/>
    </edge>
    <edge id=":A_13" function="internal">
        <lane id=":A_13_0" index="0" speed="8.00" length="10.13" shape="-3.20,-0.96 -0.60,0.60 1.05,3.35 1.60,7.20"/>
    </edge>
    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="6.51" length="9.03" shape="198.40,7.20 198.05,4.75 197.00,3.00 195.25,1.95 192.80,1.60"/>
    </edge>
    <edge id=":B_1" function="internal">
        <lane id=":B_1_0" index="0" speed="13.89" length="14.40" shape="198.40,7.20 198.40,-7.20"/>
    </edge>
    <edge id=":B_2" function="internal">
        <lane id=":B_2_0" index="0" speed="8.00" length="14.19" shape="198.40,7.20 198.95,3.35 200.60,0.60 203.35,-1.05 207.20,-1.60"/>
    </edge>
    <edge id=":B_3" function="internal">
        <lane id=":B_3_0" index="0" speed="6.51" length="9.03" shape="207.20,1.60 204.75,1.95 203.00,3.00 201.95,4.75 201.60,7.20"/>
    </edge>
    <edge id=":B_4" function="internal">
        <lane id=":B_4_0" index="0" speed="13.89" length="14.40" shape="207.20,1.60 192.80,1.60"/>
    </edge>
    <edge id=":B_5" function="internal">
        <lane id=":B_5_0" index="0" speed="8.00" length="4.07" shape="207.20,1.60 203.35,1.05 203.20,0.96"/>
    </edge>
    <edge id=":B_12" function="internal">
        <lane id=":B_12_0" index="0" speed="8.00" length="10.13" shape="203.20,0.96 200.60,-0.60 198.95,-3.35 198.40,-7.20"/>
    </edge>
    <edge id=":B_6" function="internal">
        <lane id=":B_6_0" index="0" speed="6.51" length="9.03" shape="201.60,-7.20 201.95,-4.75 203.00,-3.00 204.75,-1.95 207.20,-1.60"/>
    </edge>
    <edge id=":B_7" function="internal">
        <lane id=":B_7_0" index="0" speed="13.89" length="14.40" shape="201.60,-7.20 201.60,7.20"/>
    </edge>
    <edge id=":B_8" function="internal">
        <lane id=":B_8_0" index="0" speed="8.00" length="14.19" shape="201.60,-7.20 201.05,-3.35 199.40,-0.60 196.65,1.05 192.80,1.60"/>
    </edge>
    <edge id=":B_9" function="internal">
        <lane id=":B_9_0" index="0" speed="6.51" length="9.03" shape="192.80,-1.60 195.25,-1.95 197.00,-3.00 198.05,-4.75 198.40,-7.20"/>
    </edge>
    <edge id=":B_10" function="internal">
        <lane id=":B_10_0" index="0" speed="13.89" length="14.40" shape="192.80,-1.60 207.20,-1.60"/>
    </edge>
    <edge id=":B_11" function="internal">
        <lane id=":B_11_0" index="0" speed="8.00" length="4.07" shape="192.80,-1.60 196.65,-1.05 196.80,-0.96"/>
    </edge>
    <edge id=":B_13" function="internal">
        <lane id=":B_13_0" index="0" speed="8.00" length="10.13" shape="196.80,-0.96 199.40,0.60 201.05,3.35 201.60,7.20"/>
    </edge>
    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="6.51" length="9.03" shape="-1.60,207.20 -1.95,204.75 -3.00,203.00 -4.75,201.95 -7.20,201.60"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="13.89" length="14.40" shape="-1.60,207.20 -1.60,192.80"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" speed="8.00" length="14.19" shape="-1.60,207.20 -1.05,203.35 0.60,200.60 3.35,198.95 7.20,198.40"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="6.51" length="9.03" shape="7.20,201.60 4.75,201.95 3.00,203.00 1.95,204.75 1.60,207.20"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" speed="13.89" length="14.40" shape="7.20,201.60 -7.20,201.60"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" speed="8.00" length="4.07" shape="7.20,201.60 3.35,201.05 3.20,200.96"/>
    </edge>
    <edge id=":C_12" function="internal">
        <lane id=":C_12_0" index="0" speed="8.00" length="10.13" shape="3.20,200.96 0.60,199.40 -1.05,196.65 -1.60,192.80"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" speed="6.51" length="9.03" shape="1.60,192.80 1.95,195.25 3.00,197.00 4.75,198.05 7.20,198.40"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" speed="13.89" length="14.40" shape="1.60,192.80 1.60,207.20"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" speed="8.00" length="14.19" shape="1.60,192.80 1.05,196.65 -0.60,199.40 -3.35,201.05 -7.20,201.60"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" speed="6.51" length="9.03" shape="-7.20,198.40 -4.75,198.05 -3.00,197.00 -1.95,195.25 -1.60,192.80"/>
    </edge>
    <edge id=":C_10" function="internal">
        <lane id=":C_10_0" index="0" speed="13.89" length="14.40" shape="-7.20,198.40 7.20,198.40"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" speed="8.00" length="4.07" shape="-7.20,198.40 -3.35,198.95 -3.20,199.04"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" speed="8.00" length="10.13" shape="-3.20,199.04 -0.60,200.60 1.05,203.35 1.60,207.20"/>
    </edge>
    <edge id=":D_0" function="internal">
        <lane id=":D_0_0" index="0" speed="6.51" length="9.03" shape="198.40,207.20 198.05,204.75 197.00,203.00 195.25,201.95 192.80,201.60"/>
    </edge>
    <edge id=":D_1" function="internal">
        <lane id=":D_1_0" index="0" speed="13.89" length="14.40" shape="198.40,207.20 198.40,192.80"/>
    </edge>
    <edge id=":D_2" function="internal">
        <lane id=":D_2_0" index="0" speed="8.00" length="14.19" shape="198.40,207.20 198.95,203.35 200.60,200.60 203.35,198.95 207.20,198.40"/>
    </edge>
    <edge id=":D_3" function="internal">
        <lane id=":D_3_0" index="0" speed="6.51" length="9.03" shape="207.20,201.60 204.75,201.95 203.00,203.00 201.95,204.75 201.60,207.20"/>
    </edge>
    <edge id=":D_4" function="internal">
        <lane id=":D_4_0" index="0" speed="13.89" length="14.40" shape="207.20,201.60 192.80,201.60"/>
    </edge>
    <edge id=":D_5" function="internal">
        <lane id=":D_5_0" index="0" speed="8.00" length="4.07" shape="207.20,201.60 203.35,201.05 203.20,200.96"/>
    </edge>
    <edge id=":D_12" function="internal">
        <lane id=":D_12_0" index="0" speed="8.00" length="10.13" shape="203.20,200.96 200.60,199.40 198.95,196.65 198.40,192.80"/>
    </edge>
    <edge id=":D_6" function="internal">
        <lane id=":D_6_0" index="0" speed="6.51" length="9.03" shape="201.60,192.80 201.95,195.25 203.00,197.00 204.75,198.05 207.20,198.40"/>
    </edge>
    <edge id=":D_7" function="internal">
        <lane id=":D_7_0" index="0" speed="13.89" length="14.40" shape="201.60,192.80 201.60,207.20"/>
    </edge>
    <edge id=":D_8" function="internal">
        <lane id=":D_8_0" index="0" speed="8.00" length="14.19" shape="201.60,192.80 201.05,196.65 199.40,199.40 196.65,201.05 192.80,201.60"/>
    </edge>
    <edge id=":D_9" function="internal">
        <lane id=":D_9_0" index="0" speed="6.51" length="9.03" shape="192.80,198.40 195.25,198.05 197.00,197.00 198.05,195.25 198.40,192.80"/>
    </edge>
    <edge id=":D_10" function="internal">
        <lane id=":D_10_0" index="0" speed="13.89" length="14.40" shape="192.80,198.40 207.20,198.40"/>
    </edge>
    <edge id=":D_11" function="internal">
        <lane id=":D_11_0" index="0" speed="8.00" length="4.07" shape="192.80,198.40 196.65,198.95 196.80,199.04"/>
    </edge>
    <edge id=":D_13" function="internal">
        <lane id=":D_13_0" index="0" speed="8.00" length="10.13" shape="196.80,199.04 199.40,200.60 201.05,203.35 201.60,207.20"/>
    </edge>

    <edge id="A2As" from="A" to="As" priority="1">
        <lane id="A2As_0" index="0" speed="13.89" length="192.80" shape="-1.60,-7.20 -1.60,-200.00"/>
    </edge>
    <edge id="A2Aw" from="A" to="Aw" priority="2">
        <lane id="A2Aw_0" index="0" speed="13.89" length="192.80" shape="-7.20,1.60 -200.00,1.60"/>
    </edge>
    <edge id="A2B" from="A" to="B" priority="2">
        <lane id="A2B_0" index="0" speed="13.89" length="185.60" shape="7.20,-1.60 192.80,-1.60"/>
    </edge>
    <edge id="A2C" from="A" to="C" priority="1">
        <lane id="A2C_0" index="0" speed="13.89" length="185.60" shape="1.60,7.20 1.60,192.80"/>
    </edge>
    <edge id="As2A" from="As" to="A" priority="1">
        <lane id="As2A_0" index="0" speed="13.89" length="192.80" shape="1.60,-200.00 1.60,-7.20"/>
    </edge>
    <edge id="Aw2A" from="Aw" to="A" priority="2">
        <lane id="Aw2A_0" index="0" speed="13.89" length="192.80" shape="-200.00,-1.60 -7.20,-1.60"/>
    </edge>
    <edge id="B2A" from="B" to="A" priority="2">
        <lane id="B2A_0" index="0" speed="13.89" length="185.60" shape="192.80,1.60 7.20,1.60"/>
    </edge>
    <edge id="B2Be" from="B" to="Be" priority="2">
        <lane id="B2Be_0" index="0" speed="13.89" length="192.80" shape="207.20,-1.60 400.00,-1.60"/>
    </edge>
    <edge id="B2Bs" from="B" to="Bs" priority="1">
        <lane id="B2Bs_0" index="0" speed="13.89" length="192.80" shape="198.40,-7.20 198.40,-200.00"/>
    </edge>
    <edge id="B2D" from="B" to="D" priority="1">
        <lane id="B2D_0" index="0" speed="13.89" length="185.60" shape="201.60,7.20 201.60,192.80"/>
    </edge>
    <edge id="Be2B" from="Be" to="B" priority="2">
        <lane id="Be2B_0" index="0" speed="13.89" length="192.80" shape="400.00,1.60 207.20,1.60"/>
    </edge>
    <edge id="Bs2B" from="Bs" to="B" priority="1">
        <lane id="Bs2B_0" index="0" speed="13.89" length="192.80" shape="201.60,-200.00 201.60,-7.20"/>
    </edge>
    <edge id="C2A" from="C" to="A" priority="1">
        <lane id="C2A_0" index="0" speed="13.89" length="185.60" shape="-1.60,192.80 -1.60,7.20"/>
    </edge>
    <edge id="C2Cn" from="C" to="Cn" priority="1">
        <lane id="C2Cn_0" index="0" speed="13.89" length="192.80" shape="1.60,207.20 1.60,400.00"/>
    </edge>
    <edge id="C2Cw" from="C" to="Cw" priority="2">
        <lane id="C2Cw_0" index="0" speed="13.89" length="192.80" shape="-7.20,201.60 -200.00,201.60"/>
    </edge>
    <edge id="C2D" from="C" to="D" priority="2">
        <lane id="C2D_0" index="0" speed="13.89" length="185.60" shape="7.20,198.40 192.80,198.40"/>
    </edge>
    <edge id="Cn2C" from="Cn" to="C" priority="1">
        <lane id="Cn2C_0" index="0" speed="13.89" length="192.80" shape="-1.60,400.00 -1.60,207.20"/>
    </edge>
    <edge id="Cw2C" from="Cw" to="C" priority="2">
        <lane id="Cw2C_0" index="0" speed="13.89" length="192.80" shape="-200.00,198.40 -7.20,198.40"/>
    </edge>
    <edge id="D2B" from="D" to="B" priority="1">
        <lane id="D2B_0" index="0" speed="13.89" length="185.60" shape="198.40,192.80 198.40,7.20"/>
    </edge>
    <edge id="D2C" from="D" to="C" priority="2">
        <lane id="D2C_0" index="0" speed="13.89" length="185.60" shape="192.80,201.60 7.20,201.60"/>
    </edge>
    <edge id="D2De" from="D" to="De" priority="2">
        <lane id="D2De_0" index="0" speed="13.89" length="192.80" shape="207.20,198.40 400.00,198.40"/>
    </edge>
    <edge id="D2Dn" from="D" to="Dn" priority="1">
        <lane id="D2Dn_0" index="0" speed="13.89" length="192.80" shape="201.60,207.20 201.60,400.00"/>
    </edge>
    <edge id="De2D" from="De" to="D" priority="2">
        <lane id="De2D_0" index="0" speed="13.89" length="192.80" shape="400.00,201.60 207.20,201.60"/>
    </edge>
    <edge id="Dn2D" from="Dn" to="D" priority="1">
        <lane id="Dn2D_0" index="0" speed="13.89" length="192.80" shape="198.40,400.00 198.40,207.20"/>
    </edge>

    <junction id="A" type="priority" x="0.00" y="0.00" incLanes="C2A_0 B2A_0 As2A_0 Aw2A_0" intLanes=":A_0_0 :A_1_0 :A_2_0 :A_3_0 :A_4_0 :A_12_0 :A_6_0 :A_7_0 :A_8_0 :A_9_0 :A_10_0 :A_13_0" shape="-3.20,7.20 3.20,7.20 3.64,4.98 4.20,4.20 4.98,3.64 5.98,3.31 7.20,3.20 7.20,-3.20 4.98,-3.64 4.20,-4.20 3.64,-4.98 3.31,-5.98 3.20,-7.20 -3.20,-7.20 -3.64,-4.98 -4.20,-4.20 -4.98,-3.64 -5.98,-3.31 -7.20,-3.20 -7.20,3.20 -4.98,3.64 -4.20,4.20 -3.64,4.98 -3.31,5.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="As" type="dead_end" x="0.00" y="-200.00" incLanes="A2As_0" intLanes="" shape="0.00,-200.00 -3.20,-200.00 0.00,-200.00"/>
    <junction id="Aw" type="dead_end" x="-200.00" y="0.00" incLanes="A2Aw_0" intLanes="" shape="-200.00,0.00 -200.00,3.20 -200.00,0.00"/>
    <junction id="B" type="priority" x="200.00" y="0.00" incLanes="D2B_0 Be2B_0 Bs2B_0 A2B_0" intLanes=":B_0_0 :B_1_0 :B_2_0 :B_3_0 :B_4_0 :B_12_0 :B_6_0 :B_7_0 :B_8_0 :B_9_0 :B_10_0 :B_13_0" shape="196.80,7.20 203.20,7.20 203.64,4.98 204.20,4.20 204.98,3.64 205.98,3.31 207.20,3.20 207.20,-3.20 204.98,-3.64 204.20,-4.20 203.64,-4.98 203.31,-5.98 203.20,-7.20 196.80,-7.20 196.36,-4.98 195.80,-4.20 195.02,-3.64 194.02,-3.31 192.80,-3.20 192.80,3.20 195.02,3.64 195.80,4.20 196.36,4.98 196.69,5.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="Be" type="dead_end" x="400.00" y="0.00" incLanes="B2Be_0" intLanes="" shape="400.00,0.00 400.00,-3.20 400.00,0.00"/>
    <junction id="Bs" type="dead_end" x="200.00" y="-200.00" incLanes="B2Bs_0" intLanes="" shape="200.00,-200.00 196.80,-200.00 200.00,-200.00"/>
    <junction id="C" type="priority" x="0.00" y="200.00" incLanes="Cn2C_0 D2C_0 A2C_0 Cw2C_0" intLanes=":C_0_0 :C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_12_0 :C_6_0 :C_7_0 :C_8_0 :C_9_0 :C_10_0 :C_13_0" shape="-3.20,207.20 3.20,207.20 3.64,204.98 4.20,204.20 4.98,203.64 5.98,203.31 7.20,203.20 7.20,196.80 4.98,196.36 4.20,195.80 3.64,195.02 3.31,194.02 3.20,192.80 -3.20,192.80 -3.64,195.02 -4.20,195.80 -4.98,196.36 -5.98,196.69 -7.20,196.80 -7.20,203.20 -4.98,203.64 -4.20,204.20 -3.64,204.98 -3.31,205.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="Cn" type="dead_end" x="0.00" y="400.00" incLanes="C2Cn_0" intLanes="" shape="0.00,400.00 3.20,400.00 0.00,400.00"/>
    <junction id="Cw" type="dead_end" x="-200.00" y="200.00" incLanes="C2Cw_0" intLanes="" shape="-200.00,200.00 -200.00,203.20 -200.00,200.00"/>
    <junction id="D" type="priority" x="200.00" y="200.00" incLanes="Dn2D_0 De2D_0 B2D_0 C2D_0" intLanes=":D_0_0 :D_1_0 :D_2_0 :D_3_0 :D_4_0 :D_12_0 :D_6_0 :D_7_0 :D_8_0 :D_9_0 :D_10_0 :D_13_0" shape="196.80,207.20 203.20,207.20 203.64,204.98 204.20,204.20 204.98,203.64 205.98,203.31 207.20,203.20 207.20,196.80 204.98,196.36 204.20,195.80 203.64,195.02 203.31,194.02 203.20,192.80 196.80,192.80 196.36,195.02 195.80,195.80 195.02,196.36 194.02,196.69 192.80,196.80 192.80,203.20 195.02,203.64 195.80,204.20 196.36,204.98 196.69,205.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="De" type="dead_end" x="400.00" y="200.00" incLanes="D2De_0" intLanes="" shape="400.00,200.00 400.00,196.80 400.00,200.00"/>
    <junction id="Dn" type="dead_end" x="200.00" y="400.00" incLanes="D2Dn_0" intLanes="" shape="200.00,400.00 203.20,400.00 200.00,400.00"/>

    <junction id=":A_12_0" type="internal" x="3.20" y="0.96" incLanes=":A_5_0 Aw2A_0" intLanes=":A_1_0 :A_2_0 :A_7_0 :A_8_0 :A_9_0 :A_10_0"/>
    <junction id=":A_13_0" type="internal" x="-3.20" y="-0.96" incLanes=":A_11_0 B2A_0" intLanes=":A_1_0 :A_2_0 :A_3_0 :A_4_0 :A_7_0 :A_8_0"/>
    <junction id=":B_12_0" type="internal" x="203.20" y="0.96" incLanes=":B_5_0 A2B_0" intLanes=":B_1_0 :B_2_0 :B_7_0 :B_8_0 :B_9_0 :B_10_0"/>
    <junction id=":B_13_0" type="internal" x="196.80" y="-0.96" incLanes=":B_11_0 Be2B_0" intLanes=":B_1_0 :B_2_0 :B_3_0 :B_4_0 :B_7_0 :B_8_0"/>
    <junction id=":C_12_0" type="internal" x="3.20" y="200.96" incLanes=":C_5_0 Cw2C_0" intLanes=":C_1_0 :C_2_0 :C_7_0 :C_8_0 :C_9_0 :C_10_0"/>
    <junction id=":C_13_0" type="internal" x="-3.20" y="199.04" incLanes=":C_11_0 D2C_0" intLanes=":C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_7_0 :C_8_0"/>
    <junction id=":D_12_0" type="internal" x="203.20" y="200.96" incLanes=":D_5_0 C2D_0" intLanes=":D_1_0 :D_2_0 :D_7_0 :D_8_0 :D_9_0 :D_10_0"/>
    <junction id=":D_13_0" type="internal" x="196.80" y="199.04" incLanes=":D_11_0 De2D_0" intLanes=":D_1_0 :D_2_0 :D_3_0 :D_4_0 :D_7_0 :D_8_0"/>

    <connection from="A2B" to="B2Bs" fromLane="0" toLane="0" via=":B_9_0" dir="r" state="M"/>
    <connection from="A2B" to="B2Be" fromLane="0" toLane="0" via=":B_10_0" dir="s" state="M"/>
    <connection from="A2B" to="B2D" fromLane="0" toLane="0" via=":B_11_0" dir="l" state="m"/>
    <connection from="A2C" to="C2D" fromLane="0" toLane="0" via=":C_6_0" dir="r" state="m"/>
    <connection from="A2C" to="C2Cn" fromLane="0" toLane="0" via=":C_7_0" dir="s" state="m"/>
    <connection from="A2C" to="C2Cw" fromLane="0" toLane="0" via=":C_8_0" dir="l" state="m"/>
    <connection from="As2A" to="A2B" fromLane="0" toLane="0" via=":A_6_0" dir="r" state="m"/>
    <connection from="As2A" to="A2C" fromLane="0" toLane="0" via=":A_7_0" dir="s" state="m"/>
    <connection from="As2A" to="A2Aw" fromLane="0" toLane="0" via=":A_8_0" dir="l" state="m"/>
    <connection from="Aw2A" to="A2As" fromLane="0" toLane="0" via=":A_9_0" dir="r" state="M"/>
    <connection from="Aw2A" to="A2B" fromLane="0" toLane="0" via=":A_10_0" dir="s" state="M"/>
    <connection from="Aw2A" to="A2C" fromLane="0" toLane="0" via=":A_11_0" dir="l" state="m"/>
    <connection from="B2A" to="A2C" fromLane="0" toLane="0" via=":A_3_0" dir="r" state="M"/>
    <connection from="B2A" to="A2Aw" fromLane="0" toLane="0" via=":A_4_0" dir="s" state="M"/>
    <connection from="B2A" to="A2As" fromLane="0" toLane="0" via=":A_5_0" dir="l" state="m"/>
    <connection from="B2D" to="D2De" fromLane="0" toLane="0" via=":D_6_0" dir="r" state="m"/>
    <connection from="B2D" to="D2Dn" fromLane="0" toLane="0" via=":D_7_0" dir="s" state="m"/>
    <connection from="B2D" to="D2C" fromLane="0" toLane="0" via=":D_8_0" dir="l" state="m"/>
    <connection from="Be2B" to="B2D" fromLane="0" toLane="0" via=":B_3_0" dir="r" state="M"/>
    <connection from="Be2B" to="B2A" fromLane="0" toLane="0" via=":B_4_0" dir="s" state="M"/>
    <connection from="Be2B" to="B2Bs" fromLane="0" toLane="0" via=":B_5_0" dir="l" state="m"/>
    <connection from="Bs2B" to="B2Be" fromLane="0" toLane="0" via=":B_6_0" dir="r" state="m"/>
    <connection from="Bs2B" to="B2D" fromLane="0" toLane="0" via=":B_7_0" dir="s" state="m"/>
    <connection from="Bs2B" to="B2A" fromLane="0" toLane="0" via=":B_8_0" dir="l" state="m"/>
    <connection from="C2A" to="A2Aw" fromLane="0" toLane="0" via=":A_0_0" dir="r" state="m"/>
    <connection from="C2A" to="A2As" fromLane="0" toLane="0" via=":A_1_0" dir="s" state="m"/>
    <connection from="C2A" to="A2B" fromLane="0" toLane="0" via=":A_2_0" dir="l" state="m"/>
    <connection from="C2D" to="D2B" fromLane="0" toLane="0" via=":D_9_0" dir="r" state="M"/>
    <connection from="C2D" to="D2De" fromLane="0" toLane="0" via=":D_10_0" dir="s" state="M"/>
    <connection from="C2D" to="D2Dn" fromLane="0" toLane="0" via=":D_11_0" dir="l" state="m"/>
    <connection from="Cn2C" to="C2Cw" fromLane="0" toLane="0" via=":C_0_0" dir="r" state="m"/>
    <connection from="Cn2C" to="C2A" fromLane="0" toLane="0" via=":C_1_0" dir="s" state="m"/>
    <connection from="Cn2C" to="C2D" fromLane="0" toLane="0" via=":C_2_0" dir="l" state="m"/>
    <connection from="Cw2C" to="C2A" fromLane="0" toLane="0" via=":C_9_0" dir="r" state="M"/>
    <connection from="Cw2C" to="C2D" fromLane="0" toLane="0" via=":C_10_0" dir="s" state="M"/>
    <connection from="Cw2C" to="C2Cn" fromLane="0" toLane="0" via=":C_11_0" dir="l" state="m"/>
    <connection from="D2B" to="B2A" fromLane="0" toLane="0" via=":B_0_0" dir="r" state="m"/>
    <connection from="D2B" to="B2Bs" fromLane="0" toLane="0" via=":B_1_0" dir="s" state="m"/>
    <connection from="D2B" to="B2Be" fromLane="0" toLane="0" via=":B_2_0" dir="l" state="m"/>
    <connection from="D2C" to="C2Cn" fromLane="0" toLane="0" via=":C_3_0" dir="r" state="M"/>
    <connection from="D2C" to="C2Cw" fromLane="0" toLane="0" via=":C_4_0" dir="s" state="M"/>
    <connection from="D2C" to="C2A" fromLane="0" toLane="0" via=":C_5_0" dir="l" state="m"/>
    <connection from="De2D" to="D2Dn" fromLane="0" toLane="0" via=":D_3_0" dir="r" state="M"/>
    <connection from="De2D" to="D2C" fromLane="0" toLane="0" via=":D_4_0" dir="s" state="M"/>
    <connection from="De2D" to="D2B" fromLane="0" toLane="0" via=":D_5_0" dir="l" state="m"/>
    <connection from="Dn2D" to="D2C" fromLane="0" toLane="0" via=":D_0_0" dir="r" state="m"/>
    <connection from="Dn2D" to="D2B" fromLane="0" toLane="0" via=":D_1_0" dir="s" state="m"/>
    <connection from="Dn2D" to="D2De" fromLane="0" toLane="0" via=":D_2_0" dir="l" state="m"/>

    <connection from=":A_0" to="A2Aw" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_1" to="A2As" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_2" to="A2B" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A_3" to="A2C" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_4" to="A2Aw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_5" to="A2As" fromLane="0" toLane="0" via=":A_12_0" dir="l" state="m"/>
    <connection from=":A_12" to="A2As" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A_6" to="A2B" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_7" to="A2C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_8" to="A2Aw" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A_9" to="A2As" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_10" to="A2B" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_11" to="A2C" fromLane="0" toLane="0" via=":A_13_0" dir="l" state="m"/>
    <connection from=":A_13" to="A2C" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B_0" to="B2A" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B_1" to="B2Bs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_2" to="B2Be" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B_3" to="B2D" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B_4" to="B2A" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_5" to="B2Bs" fromLane="0" toLane="0" via=":B_12_0" dir="l" state="m"/>
    <connection from=":B_12" to="B2Bs" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B_6" to="B2Be" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B_7" to="B2D" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_8" to="B2A" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B_9" to="B2Bs" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B_10" to="B2Be" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_11" to="B2D" fromLane="0" toLane="0" via=":B_13_0" dir="l" state="m"/>
    <connection from=":B_13" to="B2D" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_0" to="C2Cw" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_1" to="C2A" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_2" to="C2D" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_3" to="C2Cn" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_4" to="C2Cw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_5" to="C2A" fromLane="0" toLane="0" via=":C_12_0" dir="l" state="m"/>
    <connection from=":C_12" to="C2A" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_6" to="C2D" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_7" to="C2Cn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_8" to="C2Cw" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_9" to="C2A" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_10" to="C2D" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_11" to="C2Cn" fromLane="0" toLane="0" via=":C_13_0" dir="l" state="m"/>
    <connection from=":C_13" to="C2Cn" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D_0" to="D2C" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D_1" to="D2B" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D_2" to="D2De" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D_3" to="D2Dn" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D_4" to="D2C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D_5" to="D2B" fromLane="0" toLane="0" via=":D_12_0" dir="l" state="m"/>
    <connection from=":D_12" to="D2B" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D_6" to="D2De" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D_7" to="D2Dn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D_8" to="D2C" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D_9" to="D2B" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D_10" to="D2De" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D_11" to="D2Dn" fromLane="0" toLane="0" via=":D_13_0" dir="l" state="m"/>
    <connection from=":D_13" to="D2Dn" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
