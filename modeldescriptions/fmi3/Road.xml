<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Road"
  instantiationToken="{89e061af-9213-391b-2845-3c4fb6fb211b}"
  description="Road profile under a tyre at speed v (lab experiment 5): sine with road-type presets, six harmonics, ISO 8608 random road, square, pulse or flat; zr(s), zr_dot = v dzr/ds, s = integral of v dt"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="Road"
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
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="RoadProfile" description="Road profile">
      <Item name="Sine" value="1" description="h0 sin(2 pi s / L + phase)"/>
      <Item name="Harmonics" value="2" description="b0 + sum_k b_k sin(k omega t + eps_k), k = 1..6, a signal in time"/>
      <Item name="ISO8608" value="3" description="ISO 8608 random road of class iso_class, from seed"/>
      <Item name="Square" value="4" description="h0 over the first half of each period L from s_start on, else 0"/>
      <Item name="Pulse" value="5" description="one bump: h0 for s_start &lt;= s &lt; s_start + L, else 0"/>
      <Item name="Flat" value="6" description="zr = 0"/>
    </EnumerationType>
    <EnumerationType name="RoadType" description="Road-type preset of the Sine profile (lab manual&apos;s table, midpoints)">
      <Item name="Custom" value="1" description="h0 and L as set"/>
      <Item name="Motorway" value="2" description="motorway / highway: h0 = 15 mm, L = 12.5 m (10-20 mm, 10-15 m)"/>
      <Item name="Urban" value="3" description="urban road, asphalt / concrete: h0 = 15 mm, L = 1.5 m (10-20 mm, 1.0-2.0 m)"/>
      <Item name="Cobbles" value="4" description="pavement, cobbles: h0 = 35 mm, L = 0.225 m (30-40 mm, 0.15-0.30 m)"/>
      <Item name="Offroad" value="5" description="off-road: h0 = 60 mm, L = 0.125 m (50-70 mm, 0.10-0.15 m)"/>
    </EnumerationType>
    <EnumerationType name="IsoClass" description="ISO 8608 road class, G_d(n0 = 0.1 cycles/m) = 16e-6 * 4^(k-1) m3">
      <Item name="A" value="1" description="very good, G_d(n0) = 16e-6 m3"/>
      <Item name="B" value="2" description="good, G_d(n0) = 64e-6 m3"/>
      <Item name="C" value="3" description="average, G_d(n0) = 256e-6 m3"/>
      <Item name="D" value="4" description="poor, G_d(n0) = 1024e-6 m3"/>
      <Item name="E" value="5" description="very poor, G_d(n0) = 4096e-6 m3"/>
      <Item name="F" value="6" description="G_d(n0) = 16384e-6 m3"/>
      <Item name="G" value="7" description="G_d(n0) = 65536e-6 m3"/>
      <Item name="H" value="8" description="G_d(n0) = 262144e-6 m3"/>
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
    <Enumeration name="profile" valueReference="1" description="Road profile" causality="parameter" variability="fixed" initial="exact" declaredType="RoadProfile" start="1"/>
    <Enumeration name="road_type" valueReference="2" description="Road-type preset: other than Custom, it replaces h0 and L by the preset&apos;s (profile must be Sine)" causality="parameter" variability="fixed" initial="exact" declaredType="RoadType" start="1"/>
    <Float64 name="h0" valueReference="3" description="Amplitude of the Sine, height of the Square and Pulse (road_type Custom)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.015"/>
    <Float64 name="L" valueReference="4" description="Wavelength of the Sine, period of the Square, length of the Pulse (road_type Custom), &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.5"/>
    <Float64 name="phase" valueReference="5" description="Phase of the Sine" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Float64 name="s_start" valueReference="6" description="Distance where the Square and the Pulse begin" causality="parameter" variability="fixed" initial="exact" unit="m" start="5"/>
    <Float64 name="b0" valueReference="7" description="Harmonics: constant part" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="b1" valueReference="8" description="Harmonics: amplitude of the 1st harmonic (frequency omega)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.01"/>
    <Float64 name="b2" valueReference="9" description="Harmonics: amplitude of the 2nd harmonic (frequency 2 omega)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.01"/>
    <Float64 name="b3" valueReference="10" description="Harmonics: amplitude of the 3rd harmonic (frequency 3 omega)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.01"/>
    <Float64 name="b4" valueReference="11" description="Harmonics: amplitude of the 4th harmonic (frequency 4 omega)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.01"/>
    <Float64 name="b5" valueReference="12" description="Harmonics: amplitude of the 5th harmonic (frequency 5 omega)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.01"/>
    <Float64 name="b6" valueReference="13" description="Harmonics: amplitude of the 6th harmonic (frequency 6 omega)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.01"/>
    <Float64 name="eps1" valueReference="14" description="Harmonics: phase of the 1st harmonic" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Float64 name="eps2" valueReference="15" description="Harmonics: phase of the 2nd harmonic" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Float64 name="eps3" valueReference="16" description="Harmonics: phase of the 3rd harmonic" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Float64 name="eps4" valueReference="17" description="Harmonics: phase of the 4th harmonic" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Float64 name="eps5" valueReference="18" description="Harmonics: phase of the 5th harmonic" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Float64 name="eps6" valueReference="19" description="Harmonics: phase of the 6th harmonic" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Float64 name="omega" valueReference="20" description="Harmonics: fundamental frequency (in time), &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="1"/>
    <Enumeration name="iso_class" valueReference="21" description="ISO 8608 road class" causality="parameter" variability="fixed" initial="exact" declaredType="IsoClass" start="3"/>
    <Int32 name="seed" valueReference="22" description="ISO 8608: seed of the random phases (same seed, same road)" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="s0" valueReference="23" description="Travelled distance at the start time" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="v" valueReference="24" description="Vehicle speed (held over each communication step; may be negative, reversing)" causality="input" variability="continuous" unit="m/s" start="10"/>
    <Float64 name="zr" valueReference="25" description="Road height under the tyre" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="zr_dot" valueReference="26" description="Road height rate: v dh/ds (dh/dt for Harmonics)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="s" valueReference="27" description="Travelled distance s = s0 + integral of v dt" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="h0_used" valueReference="28" description="Amplitude / height in use: h0, or the road_type preset&apos;s" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
    <Float64 name="L_used" valueReference="29" description="Wavelength / length in use: L, or the road_type preset&apos;s" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
    <Float64 name="Gd_n0" valueReference="30" description="ISO 8608: G_d(n0) of iso_class" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m3"/>
    <Float64 name="zr_rms_iso" valueReference="31" description="ISO 8608: RMS height of the profile of iso_class, sqrt of the PSD integral over 0.011..2.83 cycles/m" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies="24"/>
    <Output valueReference="27" dependencies=""/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
  </ModelStructure>
</fmiModelDescription>
