<?xml version="1.0" encoding="UTF-8"?>
<!-- Single-lane streets at 50 km/h; the W-E streets have priority over the S-N streets. -->
<edges>
    <edge id="A2B" from="A" to="B" numLanes="1" speed="13.89" priority="2"/>
    <edge id="B2A" from="B" to="A" numLanes="1" speed="13.89" priority="2"/>
    <edge id="C2D" from="C" to="D" numLanes="1" speed="13.89" priority="2"/>
    <edge id="D2C" from="D" to="C" numLanes="1" speed="13.89" priority="2"/>
    <edge id="A2C" from="A" to="C" numLanes="1" speed="13.89" priority="1"/>
    <edge id="C2A" from="C" to="A" numLanes="1" speed="13.89" priority="1"/>
    <edge id="B2D" from="B" to="D" numLanes="1" speed="13.89" priority="1"/>
    <edge id="D2B" from="D" to="B" numLanes="1" speed="13.89" priority="1"/>
    <edge id="As2A" from="As" to="A" numLanes="1" speed="13.89" priority="1"/>
    <edge id="A2As" from="A" to="As" numLanes="1" speed="13.89" priority="1"/>
    <edge id="Aw2A" from="Aw" to="A" numLanes="1" speed="13.89" priority="2"/>
    <edge id="A2Aw" from="A" to="Aw" numLanes="1" speed="13.89" priority="2"/>
    <edge id="Bs2B" from="Bs" to="B" numLanes="1" speed="13.89" priority="1"/>
    <edge id="B2Bs" from="B" to="Bs" numLanes="1" speed="13.89" priority="1"/>
    <edge id="Be2B" from="Be" to="B" numLanes="1" speed="13.89" priority="2"/>
    <edge id="B2Be" from="B" to="Be" numLanes="1" speed="13.89" priority="2"/>
    <edge id="Cn2C" from="Cn" to="C" numLanes="1" speed="13.89" priority="1"/>
    <edge id="C2Cn" from="C" to="Cn" numLanes="1" speed="13.89" priority="1"/>
    <edge id="Cw2C" from="Cw" to="C" numLanes="1" speed="13.89" priority="2"/>
    <edge id="C2Cw" from="C" to="Cw" numLanes="1" speed="13.89" priority="2"/>
    <edge id="Dn2D" from="Dn" to="D" numLanes="1" speed="13.89" priority="1"/>
    <edge id="D2Dn" from="D" to="Dn" numLanes="1" speed="13.89" priority="1"/>
    <edge id="De2D" from="De" to="D" numLanes="1" speed="13.89" priority="2"/>
    <edge id="D2De" from="D" to="De" numLanes="1" speed="13.89" priority="2"/>
</edges>
