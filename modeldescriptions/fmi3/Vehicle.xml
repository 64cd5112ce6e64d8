<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Vehicle"
  instantiationToken="{517b3d2f-f33e-97b3-c63f-0be4c22f1d6f}"
  description="CarMaker-style virtual vehicle (lab experiments 6-9): four-wheel handling model with roll, pitch, wheel spin, Magic Formula tyres, load transfer; Audi_R8 / BMW_5 / Custom data sets"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="Vehicle"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false"
    providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="m2/rad">
      <BaseUnit m="2" rad="-1"/>
    </Unit>
    <Unit name="m3/rad">
      <BaseUnit m="3" rad="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="Preset" description="Vehicle data set: a built-in one, or Custom for the individual vehicle-data parameters">
      <Item name="Audi_R8" value="1" description="Audi R8 V10 plus (type 4S, 2015), AWD: the car of lab experiment 7"/>
      <Item name="BMW_5" value="2" description="BMW 530i (G30, 2017), RWD: the car of lab experiments 8 and 9"/>
      <Item name="Custom" value="3" description="the individual parameters mass, Ixx, ..., roll_steer_r"/>
    </EnumerationType>
    <EnumerationType name="Drive" description="Driven wheels (open differentials: equal torque left and right)">
      <Item name="RWD" value="1" description="rear-wheel drive"/>
      <Item name="FWD" value="2" description="front-wheel drive"/>
      <Item name="AWD" value="3" description="all-wheel drive, drive_front_share of the torque on the front axle"/>
    </EnumerationType>
    <EnumerationType name="Surface" description="Road surface: the lab manual&apos;s Magic Formula coefficients B, C, D, E (both directions, all four tyres), or Custom for a tyre data set per axle">
      <Item name="DryTarmac" value="1" description="dry tarmac: B 10, C 1.9, D 1, E 0.97"/>
      <Item name="WetTarmac" value="2" description="wet tarmac: B 12, C 2.3, D 0.82, E 1"/>
      <Item name="Snow" value="3" description="snow: B 5, C 2, D 0.3, E 1"/>
      <Item name="Ice" value="4" description="ice: B 4, C 2, D 0.1, E 1"/>
      <Item name="Custom" value="5" description="the tyre data set of each axle: tyre_f.* on the front wheels, tyre_r.* on the rear wheels"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Debug: initialization, termination, solver statistics"/>
    <Category name="logCalls" description="Debug: every FMI function call with its arguments"/>
    <Category name="logStatusWarning" description="Warnings (always logged)"/>
    <Category name="logStatusError" description="Errors: the reason of every fmi3Error (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Enumeration name="preset" valueReference="1" description="Vehicle data set: Audi_R8 or BMW_5 use the built-in data and ignore the individual vehicle-data parameters (which are still checked); Custom uses them" causality="parameter" variability="fixed" initial="exact" declaredType="Preset" start="2"/>
    <Float64 name="mass" valueReference="2" description="Vehicle mass incl. driver (&gt; 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1605"/>
    <Float64 name="Ixx" valueReference="3" description="Roll inertia of the body about its CoG (&gt; 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="640"/>
    <Float64 name="Iyy" valueReference="4" description="Pitch inertia about the CoG (&gt; 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="2940"/>
    <Float64 name="Izz" valueReference="5" description="Yaw inertia about the CoG (&gt; 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="3200"/>
    <Float64 name="lf" valueReference="6" description="Distance CoG to front axle (&gt; 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.4875"/>
    <Float64 name="lr" valueReference="7" description="Distance CoG to rear axle (&gt; 0); wheelbase = lf + lr [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.4875"/>
    <Float64 name="track_f" valueReference="8" description="Front track width (&gt; 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.605"/>
    <Float64 name="track_r" valueReference="9" description="Rear track width (&gt; 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.63"/>
    <Float64 name="h_cg" valueReference="10" description="CoG height above ground (&gt; 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.53"/>
    <Float64 name="h_rc_f" valueReference="11" description="Front roll-centre height (0 &lt;= h_rc_f &lt; h_cg) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.07"/>
    <Float64 name="h_rc_r" valueReference="12" description="Rear roll-centre height (0 &lt;= h_rc_r &lt; h_cg) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.12"/>
    <Float64 name="k_roll_f" valueReference="13" description="Front roll stiffness, springs + anti-roll bar (&gt;= 0; k_roll_f + k_roll_r &gt; m g h&apos;) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="N.m/rad" start="71800"/>
    <Float64 name="k_roll_r" valueReference="14" description="Rear roll stiffness, springs + anti-roll bar (&gt;= 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="N.m/rad" start="47900"/>
    <Float64 name="c_roll_f" valueReference="15" description="Front roll damping (&gt;= 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" start="4100"/>
    <Float64 name="c_roll_r" valueReference="16" description="Rear roll damping (&gt;= 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" start="2700"/>
    <Float64 name="k_pitch" valueReference="17" description="Pitch stiffness of the suspension (&gt; m g h_cg) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="N.m/rad" start="237000"/>
    <Float64 name="c_pitch" valueReference="18" description="Pitch damping (&gt;= 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" start="20800"/>
    <Float64 name="r_wheel" valueReference="19" description="Effective rolling radius of the wheels (&gt; 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.333"/>
    <Float64 name="J_wheel" valueReference="20" description="Spin inertia of one wheel: tyre, rim, brake disc, hub (&gt; 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="1.2"/>
    <Enumeration name="drive" valueReference="21" description="Driven wheels (Custom data set; start = BMW_5: RWD)" causality="parameter" variability="fixed" initial="exact" declaredType="Drive" start="1"/>
    <Float64 name="T_drive_max" valueReference="22" description="Drive torque at the wheels at full throttle, all driven wheels together (&gt;= 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="N.m" start="4400"/>
    <Float64 name="P_drive_max" valueReference="23" description="Drive power at the wheels at full throttle: torque = throttle min(T_drive_max, P_drive_max/omega) (&gt;= 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="W" start="166500"/>
    <Float64 name="drive_front_share" valueReference="24" description="Share of the drive torque on the front axle when drive = AWD (0..1) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.4"/>
    <Float64 name="T_brake_max" valueReference="25" description="Brake torque at full pedal, all wheels together (&gt;= 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="N.m" start="7900"/>
    <Float64 name="brake_front_share" valueReference="26" description="Share of the brake torque on the front axle (0..1), split equally left/right [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.7"/>
    <Float64 name="CdA" valueReference="27" description="Aerodynamic drag coefficient times frontal area (&gt;= 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="m2" start="0.58"/>
    <Float64 name="f_roll" valueReference="28" description="Rolling resistance coefficient (&gt;= 0) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.01"/>
    <Float64 name="k_susp_f" valueReference="29" description="Suspension wheel rate of a front corner (spring rate at the wheel), &gt; 0; with k_tyre it sets how a road height under the wheel loads it [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="24000"/>
    <Float64 name="k_susp_r" valueReference="30" description="Suspension wheel rate of a rear corner, &gt; 0 [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="30000"/>
    <Float64 name="k_tyre" valueReference="31" description="Vertical stiffness of one tyre, &gt; 0: a corner&apos;s rate is k_susp k_tyre / (k_susp + k_tyre) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="250000"/>
    <Float64 name="CyA" valueReference="32" description="Aerodynamic side force: slope of its coefficient in the air&apos;s side-slip angle times frontal area, &gt;= 0: side force -0.5 rho CyA V v_r (about -q CyA beta) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="m2/rad" start="3.5"/>
    <Float64 name="CnAL" valueReference="33" description="Aerodynamic yaw moment: slope of its coefficient times frontal area and wheelbase (&gt; 0: centre of pressure ahead of the CoG, the nose turns away from the wind): yaw moment -0.5 rho CnAL V v_r [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="m3/rad" start="2.6"/>
    <Float64 name="steer_max" valueReference="34" description="Road-wheel steer angle limit: steer is clipped to +-steer_max (0 &lt; steer_max &lt; 1.5) [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.52"/>
    <Float64 name="roll_steer_f" valueReference="35" description="Front roll steer: the front wheels steer by -roll_steer_f * roll (&gt; 0: roll understeer), |.| &lt;= 1 [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.08"/>
    <Float64 name="roll_steer_r" valueReference="36" description="Rear roll steer: the rear wheels steer by +roll_steer_r * roll (&gt; 0: roll understeer), |.| &lt;= 1 [Custom data set; start = BMW_5]" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.05"/>
    <Enumeration name="surface" valueReference="37" description="Road surface of all four tyres (used with every preset); Custom: the tyre data sets tyre_f.* and tyre_r.*" causality="parameter" variability="fixed" initial="exact" declaredType="Surface" start="1"/>
    <Float64 name="tyre_f.Bx" valueReference="38" description="Tyre data set, front axle: Longitudinal stiffness factor Bx (&gt; 0) [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" start="10"/>
    <Float64 name="tyre_f.Cx" valueReference="39" description="Tyre data set, front axle: Longitudinal shape factor Cx (&gt; 1: the curve must have a peak) [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" start="1.9"/>
    <Float64 name="tyre_f.Dx" valueReference="40" description="Tyre data set, front axle: Longitudinal peak factor Dx at the nominal load Fz0 (peak friction coefficient, &gt; 0) [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" start="1"/>
    <Float64 name="tyre_f.Ex" valueReference="41" description="Tyre data set, front axle: Longitudinal curvature factor Ex (&lt;= 1) [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.97"/>
    <Float64 name="tyre_f.By" valueReference="42" description="Tyre data set, front axle: Lateral stiffness factor By (&gt; 0); cornering stiffness at Fz0 = By Cy Dy Fz0 [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" start="10"/>
    <Float64 name="tyre_f.Cy" valueReference="43" description="Tyre data set, front axle: Lateral shape factor Cy (&gt; 1: the curve must have a peak) [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" start="1.9"/>
    <Float64 name="tyre_f.Dy" valueReference="44" description="Tyre data set, front axle: Lateral peak factor Dy at the nominal load Fz0 (peak friction coefficient, &gt; 0) [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" start="1"/>
    <Float64 name="tyre_f.Ey" valueReference="45" description="Tyre data set, front axle: Lateral curvature factor Ey (&lt;= 1) [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.97"/>
    <Float64 name="tyre_f.Fz0" valueReference="46" description="Tyre data set, front axle: Nominal load Fz0 of the load dependence (&gt; 0) [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="N" start="4000"/>
    <Float64 name="tyre_f.dDx" valueReference="47" description="Tyre data set, front axle: Load sensitivity of Dx: Dx(Fz) = Dx (1 + dDx (Fz - Fz0)/Fz0), the peak force held beyond its maximum; in [-1, 0], 0: none [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1" max="0" start="0"/>
    <Float64 name="tyre_f.dDy" valueReference="48" description="Tyre data set, front axle: Load sensitivity of Dy: Dy(Fz) = Dy (1 + dDy (Fz - Fz0)/Fz0), the peak force held beyond its maximum; in [-1, 0], 0: none [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1" max="0" start="0"/>
    <Float64 name="tyre_f.dKx" valueReference="49" description="Tyre data set, front axle: Load sensitivity of the longitudinal slip stiffness: K(Fz) = Bx Cx Dx Fz (1 + dKx (Fz - Fz0)/Fz0); in [-1, 0], 0: none [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1" max="0" start="0"/>
    <Float64 name="tyre_f.dKy" valueReference="50" description="Tyre data set, front axle: Load sensitivity of the cornering stiffness: K(Fz) = By Cy Dy Fz (1 + dKy (Fz - Fz0)/Fz0); in [-1, 0], 0: none [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1" max="0" start="0"/>
    <Float64 name="tyre_f.t0" valueReference="51" description="Tyre data set, front axle: Pneumatic trail at zero slip (brush model; Mz = -t Fy), &gt;= 0 [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.03"/>
    <Float64 name="tyre_r.Bx" valueReference="52" description="Tyre data set, rear axle: Longitudinal stiffness factor Bx (&gt; 0) [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" start="10"/>
    <Float64 name="tyre_r.Cx" valueReference="53" description="Tyre data set, rear axle: Longitudinal shape factor Cx (&gt; 1: the curve must have a peak) [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" start="1.9"/>
    <Float64 name="tyre_r.Dx" valueReference="54" description="Tyre data set, rear axle: Longitudinal peak factor Dx at the nominal load Fz0 (peak friction coefficient, &gt; 0) [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" start="1"/>
    <Float64 name="tyre_r.Ex" valueReference="55" description="Tyre data set, rear axle: Longitudinal curvature factor Ex (&lt;= 1) [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.97"/>
    <Float64 name="tyre_r.By" valueReference="56" description="Tyre data set, rear axle: Lateral stiffness factor By (&gt; 0); cornering stiffness at Fz0 = By Cy Dy Fz0 [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" start="10"/>
    <Float64 name="tyre_r.Cy" valueReference="57" description="Tyre data set, rear axle: Lateral shape factor Cy (&gt; 1: the curve must have a peak) [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" start="1.9"/>
    <Float64 name="tyre_r.Dy" valueReference="58" description="Tyre data set, rear axle: Lateral peak factor Dy at the nominal load Fz0 (peak friction coefficient, &gt; 0) [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" start="1"/>
    <Float64 name="tyre_r.Ey" valueReference="59" description="Tyre data set, rear axle: Lateral curvature factor Ey (&lt;= 1) [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.97"/>
    <Float64 name="tyre_r.Fz0" valueReference="60" description="Tyre data set, rear axle: Nominal load Fz0 of the load dependence (&gt; 0) [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="N" start="4000"/>
    <Float64 name="tyre_r.dDx" valueReference="61" description="Tyre data set, rear axle: Load sensitivity of Dx: Dx(Fz) = Dx (1 + dDx (Fz - Fz0)/Fz0), the peak force held beyond its maximum; in [-1, 0], 0: none [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1" max="0" start="0"/>
    <Float64 name="tyre_r.dDy" valueReference="62" description="Tyre data set, rear axle: Load sensitivity of Dy: Dy(Fz) = Dy (1 + dDy (Fz - Fz0)/Fz0), the peak force held beyond its maximum; in [-1, 0], 0: none [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1" max="0" start="0"/>
    <Float64 name="tyre_r.dKx" valueReference="63" description="Tyre data set, rear axle: Load sensitivity of the longitudinal slip stiffness: K(Fz) = Bx Cx Dx Fz (1 + dKx (Fz - Fz0)/Fz0); in [-1, 0], 0: none [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1" max="0" start="0"/>
    <Float64 name="tyre_r.dKy" valueReference="64" description="Tyre data set, rear axle: Load sensitivity of the cornering stiffness: K(Fz) = By Cy Dy Fz (1 + dKy (Fz - Fz0)/Fz0); in [-1, 0], 0: none [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1" max="0" start="0"/>
    <Float64 name="tyre_r.t0" valueReference="65" description="Tyre data set, rear axle: Pneumatic trail at zero slip (brush model; Mz = -t Fy), &gt;= 0 [used when surface = Custom]" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.03"/>
    <Float64 name="rho_air" valueReference="66" description="Air density (used with every preset), &gt;= 0; ignored when air_from_state" causality="parameter" variability="fixed" initial="exact" unit="kg/m3" start="1.2"/>
    <Boolean name="air_from_state" valueReference="67" description="Take the air density from T_air and p_air (ideal gas, dry air: rho = p_air / (287.05 T_air)) instead of rho_air" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="T_air" valueReference="68" description="Air temperature (&gt; 0), used when air_from_state" causality="parameter" variability="fixed" initial="exact" unit="K" start="293.15"/>
    <Float64 name="p_air" valueReference="69" description="Air pressure (&gt; 0), used when air_from_state" causality="parameter" variability="fixed" initial="exact" unit="Pa" start="101325"/>
    <Float64 name="rho_air_used" valueReference="70" description="Air density in use (rho_air, or p_air / (287.05 T_air))" causality="calculatedParameter" variability="fixed" initial="calculated" unit="kg/m3"/>
    <Float64 name="x0" valueReference="71" description="Initial x position of the CoG (global frame)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="y0" valueReference="72" description="Initial y position of the CoG (global frame)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="yaw0" valueReference="73" description="Initial heading (yaw angle, counter-clockwise from the global x axis)" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Float64 name="v0" valueReference="74" description="Initial forward speed; the wheels start spinning at v0 / r_wheel" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0"/>
    <Float64 name="steer" valueReference="75" description="Front road-wheel steer angle, positive = left turn (clipped to +-steer_max)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="throttle" valueReference="76" description="Accelerator pedal 0..1 (clipped)" causality="input" variability="continuous" unit="1" start="0"/>
    <Float64 name="brake" valueReference="77" description="Brake pedal 0..1 (clipped): brake torque = brake * T_brake_max, split by brake_front_share" causality="input" variability="continuous" unit="1" start="0"/>
    <Float64 name="mu_fl" valueReference="78" description="Road friction scale under the front left wheel (&gt;= 0; 1: the tyre&apos;s own friction): its peak factors Dx, Dy times it, B divided by it (MF-Tyre&apos;s lambda_mu: the peak force scales, the slip stiffness stays)" causality="input" variability="continuous" unit="1" min="0" start="1"/>
    <Float64 name="mu_fr" valueReference="79" description="Road friction scale under the front right wheel (&gt;= 0; 1: the tyre&apos;s own friction): its peak factors Dx, Dy times it, B divided by it (MF-Tyre&apos;s lambda_mu: the peak force scales, the slip stiffness stays)" causality="input" variability="continuous" unit="1" min="0" start="1"/>
    <Float64 name="mu_rl" valueReference="80" description="Road friction scale under the rear left wheel (&gt;= 0; 1: the tyre&apos;s own friction): its peak factors Dx, Dy times it, B divided by it (MF-Tyre&apos;s lambda_mu: the peak force scales, the slip stiffness stays)" causality="input" variability="continuous" unit="1" min="0" start="1"/>
    <Float64 name="mu_rr" valueReference="81" description="Road friction scale under the rear right wheel (&gt;= 0; 1: the tyre&apos;s own friction): its peak factors Dx, Dy times it, B divided by it (MF-Tyre&apos;s lambda_mu: the peak force scales, the slip stiffness stays)" causality="input" variability="continuous" unit="1" min="0" start="1"/>
    <Float64 name="zr_fl" valueReference="82" description="Road height under the front left wheel (positive: a bump): the wheel load rises by k_susp k_tyre/(k_susp + k_tyre) times it, the body not following (no heave state; a dip can lift the wheel)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="zr_fr" valueReference="83" description="Road height under the front right wheel (positive: a bump): the wheel load rises by k_susp k_tyre/(k_susp + k_tyre) times it, the body not following (no heave state; a dip can lift the wheel)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="zr_rl" valueReference="84" description="Road height under the rear left wheel (positive: a bump): the wheel load rises by k_susp k_tyre/(k_susp + k_tyre) times it, the body not following (no heave state; a dip can lift the wheel)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="zr_rr" valueReference="85" description="Road height under the rear right wheel (positive: a bump): the wheel load rises by k_susp k_tyre/(k_susp + k_tyre) times it, the body not following (no heave state; a dip can lift the wheel)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wind_speed" valueReference="86" description="Wind speed over the ground (&gt;= 0)" causality="input" variability="continuous" unit="m/s" min="0" start="0"/>
    <Float64 name="wind_direction" valueReference="87" description="Direction the wind blows towards, global frame, counter-clockwise from +x (-pi/2: a wind from the left of a car heading +x)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="grade" valueReference="88" description="Road slope under the car along the body x axis (positive: nose up), |.| &lt; 1: gravity adds -g sin(grade) to Car.ax" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="bank" valueReference="89" description="Road slope under the car along the body y axis (positive: left side up, a crossfall), |.| &lt; 1: gravity adds -g sin(bank) to Car.ay" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="Car.x" valueReference="90" description="Global x position of the CoG" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="Car.y" valueReference="91" description="Global y position of the CoG" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="Car.Yaw" valueReference="92" description="Yaw angle (heading), counter-clockwise from the global x axis; continuous (not wrapped to +-pi)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="Car.v" valueReference="93" description="Speed magnitude sqrt(vx^2 + vy^2)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="Car.vx" valueReference="94" description="Longitudinal velocity of the CoG, body frame" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="Car.vy" valueReference="95" description="Lateral velocity of the CoG, body frame (positive to the left)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="Car.ax" valueReference="96" description="Longitudinal acceleration of the CoG, body frame: vx&apos; - vy r" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="Car.ay" valueReference="97" description="Lateral acceleration of the CoG, body frame, incl. centripetal: vy&apos; + vx r" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="Car.YawRate" valueReference="98" description="Yaw rate r (positive to the left)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="Car.SideSlip" valueReference="99" description="Body side slip angle atan2(vy, vx)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="Car.roll" valueReference="100" description="Roll angle of the body (positive: right side down, i.e. positive in a left turn)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="Car.rollvel" valueReference="101" description="Roll rate of the body" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="Car.pitch" valueReference="102" description="Pitch angle of the body (positive: nose down, i.e. positive when braking)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="Car.pitchvel" valueReference="103" description="Pitch rate of the body" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="Car.Distance" valueReference="104" description="Distance travelled (integral of Car.v)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="Car.Fxfl" valueReference="105" description="Longitudinal tyre force, front left, wheel frame (positive: driving)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="Car.Fxfr" valueReference="106" description="Longitudinal tyre force, front right, wheel frame (positive: driving)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="Car.Fxrl" valueReference="107" description="Longitudinal tyre force, rear left, wheel frame (positive: driving)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="Car.Fxrr" valueReference="108" description="Longitudinal tyre force, rear right, wheel frame (positive: driving)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="Car.Fyfl" valueReference="109" description="Lateral tyre force, front left, wheel frame (positive: to the left)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="Car.Fyfr" valueReference="110" description="Lateral tyre force, front right, wheel frame (positive: to the left)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="Car.Fyrl" valueReference="111" description="Lateral tyre force, rear left, wheel frame (positive: to the left)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="Car.Fyrr" valueReference="112" description="Lateral tyre force, rear right, wheel frame (positive: to the left)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="Car.Fzfl" valueReference="113" description="Vertical tyre load, front left (0: wheel lifted)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="Car.Fzfr" valueReference="114" description="Vertical tyre load, front right (0: wheel lifted)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="Car.Fzrl" valueReference="115" description="Vertical tyre load, rear left (0: wheel lifted)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="Car.Fzrr" valueReference="116" description="Vertical tyre load, rear right (0: wheel lifted)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="Car.WheelSpd_FL" valueReference="117" description="Wheel spin speed, front left" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="Car.WheelSpd_FR" valueReference="118" description="Wheel spin speed, front right" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="Car.WheelSpd_RL" valueReference="119" description="Wheel spin speed, rear left" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="Car.WheelSpd_RR" valueReference="120" description="Wheel spin speed, rear right" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="Car.LongSlipFL" valueReference="121" description="Longitudinal slip kappa = (omega r - v_x)/V, front left (positive: driving, -1: locked)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="Car.LongSlipFR" valueReference="122" description="Longitudinal slip kappa = (omega r - v_x)/V, front right (positive: driving, -1: locked)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="Car.LongSlipRL" valueReference="123" description="Longitudinal slip kappa = (omega r - v_x)/V, rear left (positive: driving, -1: locked)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="Car.LongSlipRR" valueReference="124" description="Longitudinal slip kappa = (omega r - v_x)/V, rear right (positive: driving, -1: locked)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="Car.SlipAngleFL" valueReference="125" description="Slip angle alpha = atan(-v_y/V), front left (positive gives positive Fy)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="Car.SlipAngleFR" valueReference="126" description="Slip angle alpha = atan(-v_y/V), front right (positive gives positive Fy)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="Car.SlipAngleRL" valueReference="127" description="Slip angle alpha = atan(-v_y/V), rear left (positive gives positive Fy)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="Car.SlipAngleRR" valueReference="128" description="Slip angle alpha = atan(-v_y/V), rear right (positive gives positive Fy)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="Brake.Trq_FL_Tot" valueReference="129" description="Brake (caliper) torque, front left: brake * T_brake_max * axle share / 2 (&gt;= 0)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="Brake.Trq_FR_Tot" valueReference="130" description="Brake (caliper) torque, front right: brake * T_brake_max * axle share / 2 (&gt;= 0)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="Brake.Trq_RL_Tot" valueReference="131" description="Brake (caliper) torque, rear left: brake * T_brake_max * axle share / 2 (&gt;= 0)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="Brake.Trq_RR_Tot" valueReference="132" description="Brake (caliper) torque, rear right: brake * T_brake_max * axle share / 2 (&gt;= 0)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Int32 name="Car.WheelLift" valueReference="133" description="Number of wheels lifted off the ground (Fz = 0) now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="Car.WheelLiftMax" valueReference="134" description="Largest Car.WheelLift seen at any communication point since initialization" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="wheelbase" valueReference="135" description="Wheelbase lf + lr of the data set in use" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
    <Float64 name="Fz_static_f" valueReference="136" description="Static load of one front wheel, m g lr / (2 L)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N"/>
    <Float64 name="Fz_static_r" valueReference="137" description="Static load of one rear wheel, m g lf / (2 L)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N"/>
    <Float64 name="SSF" valueReference="138" description="Static stability factor (track_f + track_r) / (4 h_cg): rigid-vehicle rollover threshold in g" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1"/>
    <Float64 name="ay_lift" valueReference="139" description="Quasi-steady lateral acceleration at which the first inner wheel lifts (roll and roll centres included)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m/s2"/>
    <Float64 name="roll_per_g" valueReference="140" description="Steady-state roll angle at ay = 1 g: m g h&apos; / (k_roll_f + k_roll_r - m g h&apos;)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="rad"/>
    <Float64 name="understeer_per_g" valueReference="141" description="Understeer gradient of the linear single-track model at 1 g: steer - L/R at ay = 1 g (tyres with trail, roll steer)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="rad"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="90" dependencies=""/>
    <Output valueReference="91" dependencies=""/>
    <Output valueReference="92" dependencies=""/>
    <Output valueReference="93" dependencies=""/>
    <Output valueReference="94" dependencies=""/>
    <Output valueReference="95" dependencies=""/>
    <Output valueReference="96" dependencies="75 78 79 80 81 82 83 84 85 88"/>
    <Output valueReference="97" dependencies="75 78 79 80 81 82 83 84 85 89"/>
    <Output valueReference="98" dependencies=""/>
    <Output valueReference="99" dependencies=""/>
    <Output valueReference="100" dependencies=""/>
    <Output valueReference="101" dependencies=""/>
    <Output valueReference="102" dependencies=""/>
    <Output valueReference="103" dependencies=""/>
    <Output valueReference="104" dependencies=""/>
    <Output valueReference="105" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="106" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="107" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="108" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="109" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="110" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="111" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="112" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="113" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="114" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="115" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="116" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="117" dependencies=""/>
    <Output valueReference="118" dependencies=""/>
    <Output valueReference="119" dependencies=""/>
    <Output valueReference="120" dependencies=""/>
    <Output valueReference="121" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="122" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="123" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="124" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="125" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="126" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="127" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="128" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="129" dependencies="77"/>
    <Output valueReference="130" dependencies="77"/>
    <Output valueReference="131" dependencies="77"/>
    <Output valueReference="132" dependencies="77"/>
    <Output valueReference="133" dependencies="75 78 79 80 81 82 83 84 85"/>
    <Output valueReference="134" dependencies="75 78 79 80 81 82 83 84 85"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="90"/>
    <InitialUnknown valueReference="91"/>
    <InitialUnknown valueReference="92"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="94"/>
    <InitialUnknown valueReference="95"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="97"/>
    <InitialUnknown valueReference="98"/>
    <InitialUnknown valueReference="99"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="128"/>
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
  </ModelStructure>
</fmiModelDescription>
