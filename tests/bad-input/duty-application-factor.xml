<?xml version="1.0" encoding="UTF-8"?>
<!--
  The paper's machine (Salinic et al., section 3) through a whole working cycle:
    digging   3.0 s  the paper's digging task with q4(t) = +0.1744 t^3 - 0.7848 t^2 (the
                     rest-to-rest reading, see cases/salinic-digging-rest-to-rest.xml) and
                     the paper's digging force F_W(t), eq. 16;
    lifting   2.5 s  boom up, stick in, with the soil in the bucket;
    swinging  4.0 s  slew 90 degrees loaded (quintic rest-to-rest);
    dumping   2.0 s  bucket and stick open, the soil leaves the bucket;
    returning 4.0 s  slew back 90 degrees empty;
    lowering  2.5 s  boom down, back to the digging pose (the cycle closes on itself).
  Duty: 150 such cycles an hour, 1500 h a year for 10 years; candidates from the sample
  catalogue standards/catalogue-sample.xml (sample data, rated from geometry: pre-sizing).
  Masses, lengths and the xi inertias are the paper's; the inertia components the paper does
  not give are plausible values for slender bodies (for the slewing motion they matter):
  platform 10/12/15 t m^2, boom yy 0.3 t m^2 and zz = xx, stick yy 60 kg m^2 and zz = xx,
  bucket yy 150 kg m^2 and zz = xx.  Soil: 900 kg (0.5 m^3 at 1.8 t/m^3) at 0.6 m along the
  bucket, 0.25 m toward zeta.  Sampled every 0.01 s.
-->
<dutycycle xmlns="urn:slewlife:dutycycle:1" name="excavator-working-cycle">
  <machine>
    <gravity>0 0 -9.81</gravity>
    <ring-to-slew-axis>0 0 0.76</ring-to-slew-axis>
    <body name="platform" mass="6420">
      <axis>0 0 1</axis>
      <centre length="0.61" angle="3.49305"/>
      <next-joint length="0.05" angle="0"/>
      <inertia xx="10" yy="12" zz="15" unit="t·m²"/>
    </body>
    <body name="boom" mass="1566">
      <axis>1 0 0</axis>
      <centre length="2.71" angle="0.2566"/>
      <next-joint length="5.16" angle="0"/>
      <inertia xx="14250.6" yy="300" zz="14250.6"/>
    </body>
    <body name="stick" mass="735">
      <axis>1 0 0</axis>
      <centre length="0.64" angle="0.3316"/>
      <next-joint length="2.59" angle="0"/>
      <inertia xx="727.7" yy="60" zz="727.7"/>
    </body>
    <body name="bucket" mass="432">
      <axis>1 0 0</axis>
      <centre length="0.65" angle="0.3944"/>
      <inertia xx="224.6" yy="150" zz="224.6"/>
      <tool length="1.33" angle="1.92" bottom-angle="1.0472" delta="0.1"/>
    </body>
    <payload name="soil" body="bucket" mass="900">
      <centre>0 0.6 0.25</centre>
      <inertia xx="60" yy="60" zz="60"/>
    </payload>
  </machine>
  <cycle name="truck-loading" step="0.01">
    <phase name="digging" duration="3">
      <joint body="platform"><polynomial>0</polynomial></joint>
      <joint body="boom"><polynomial>-0.1744</polynomial></joint>
      <joint body="stick"><polynomial>0.436</polynomial></joint>
      <joint body="bucket"><polynomial>0 0 -0.7848 0.1744</polynomial></joint>
      <digging-force unit="kN"><polynomial>0 35.9936 -18.097 2.1812</polynomial></digging-force>
    </phase>
    <phase name="lifting" duration="2.5">
      <joint body="platform"><polynomial>0</polynomial></joint>
      <joint body="boom"><rest-to-rest from="-0.1744" to="0.35"/></joint>
      <joint body="stick"><rest-to-rest from="0.436" to="0.2"/></joint>
      <joint body="bucket"><polynomial>-2.3544</polynomial></joint>
      <carry payload="soil"/>
    </phase>
    <phase name="swinging" duration="4">
      <joint body="platform" unit="deg"><rest-to-rest from="0" to="90"/></joint>
      <joint body="boom"><polynomial>0.35</polynomial></joint>
      <joint body="stick"><polynomial>0.2</polynomial></joint>
      <joint body="bucket"><polynomial>-2.3544</polynomial></joint>
      <carry payload="soil"/>
    </phase>
    <phase name="dumping" duration="2">
      <joint body="platform" unit="deg"><polynomial>90</polynomial></joint>
      <joint body="boom"><polynomial>0.35</polynomial></joint>
      <joint body="stick"><rest-to-rest from="0.2" to="0.6"/></joint>
      <joint body="bucket"><rest-to-rest from="-2.3544" to="-0.5"/></joint>
    </phase>
    <phase name="returning" duration="4">
      <joint body="platform" unit="deg"><rest-to-rest from="90" to="0"/></joint>
      <joint body="boom"><polynomial>0.35</polynomial></joint>
      <joint body="stick"><polynomial>0.6</polynomial></joint>
      <joint body="bucket"><polynomial>-0.5</polynomial></joint>
    </phase>
    <phase name="lowering" duration="2.5">
      <joint body="platform"><polynomial>0</polynomial></joint>
      <joint body="boom"><rest-to-rest from="0.35" to="-0.1744"/></joint>
      <joint body="stick"><rest-to-rest from="0.6" to="0.436"/></joint>
      <joint body="bucket"><rest-to-rest from="-0.5" to="0"/></joint>
    </phase>
  </cycle>
  <!-- the suspension ring's weld to the undercarriage: the stress per unit of tilting moment
       is an example figure (an FE model of the ring gives the real one) -->
  <structure>
    <detail name="ring-weld" signal="M" stress-factor="0.25" unit="MPa/(kN·m)" category="EN1993-1-9:71"/>
  </structure>
  <candidates catalogue="../standards/catalogue-sample.xml"/>
  <!-- an NLGI 2 lithium EP grease, mineral base oil ISO VG 220, at 45 degC, on a site with dust -->
  <lubricant name="EP2-lithium" kind="grease" nu40="220" nu100="19" density="900" base-oil="mineral"
             nlgi="2" temperature="45" cleanliness="typical-contamination" raceway-roughness="0.3"
             element-roughness="0.05" conformity="0.53" dusty="true"/>
  <!-- 1500 operating hours a year for 10 years, all of it truck loading at 150 cycles/h -->
  <duty hours-per-year="1500" target-years="10" reliability="90" application-factor="0.9">
    <use cycle="truck-loading" share="1" cycles-per-hour="150"/>
  </duty>
</dutycycle>
