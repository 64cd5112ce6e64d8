<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="QuarterCar"
  instantiationToken="{fa75ce48-72f4-91db-e489-a8908012af3d}"
  description="Quarter car (lab experiment 3): sprung and unsprung mass on suspension and tyre spring-dampers, driven by the road height"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="QuarterCar"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    needsCompletedIntegratorStep="false"
    providesEvaluateDiscreteStates="false"/>
  <CoSimulation
    modelIdentifier="QuarterCar"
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
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Debug: initialization, termination, solver statistics"/>
    <Category name="logCalls" description="Debug: every FMI function call with its arguments"/>
    <Category name="logStatusWarning" description="Warnings (always logged)"/>
    <Category name="logStatusError" description="Errors: the reason of every fmi3Error (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="ms" valueReference="1" description="Sprung mass (quarter of the body)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="208"/>
    <Float64 name="mu" valueReference="2" description="Unsprung mass (wheel, tyre, brake, half the suspension links)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="28"/>
    <Float64 name="ks" valueReference="3" description="Suspension spring stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="18709"/>
    <Float64 name="cs" valueReference="4" description="Suspension damping (shock absorber)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="1300"/>
    <Float64 name="kt" valueReference="5" description="Tyre vertical stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="127200"/>
    <Float64 name="ct" valueReference="6" description="Tyre vertical damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="10"/>
    <Float64 name="g" valueReference="7" description="Gravity, for the static part of F_tyre only (displacements are from static equilibrium)" causality="parameter" variability="fixed" initial="exact" unit="m/s2" start="9.81"/>
    <Float64 name="zs0" valueReference="8" description="Initial sprung-mass displacement from static equilibrium" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="vs0" valueReference="9" description="Initial sprung-mass velocity" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0"/>
    <Float64 name="zu0" valueReference="10" description="Initial unsprung-mass displacement from static equilibrium" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="vu0" valueReference="11" description="Initial unsprung-mass velocity" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0"/>
    <Float64 name="zr" valueReference="12" description="Road height under the tyre (held over each communication step)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="zr_dot" valueReference="13" description="Road height rate seen by the tyre damper" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="zs" valueReference="14" description="Sprung-mass (body) displacement from static equilibrium" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="zu" valueReference="15" description="Unsprung-mass (wheel) displacement from static equilibrium" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vs" valueReference="16" description="Sprung-mass velocity" causality="output" variability="continuous" initial="calculated" unit="m/s" derivative="14"/>
    <Float64 name="vu" valueReference="17" description="Unsprung-mass velocity" causality="output" variability="continuous" initial="calculated" unit="m/s" derivative="15"/>
    <Float64 name="acc_s" valueReference="18" description="Sprung-mass (body) acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2" derivative="16"/>
    <Float64 name="acc_u" valueReference="19" description="Unsprung-mass (wheel) acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2" derivative="17"/>
    <Float64 name="susp_travel" valueReference="20" description="Suspension travel zs - zu (positive: extension)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tyre_defl" valueReference="21" description="Tyre deflection zu - zr (negative: compression beyond static)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="F_tyre" valueReference="22" description="Vertical tyre contact force incl. static load (ms+mu) g, compression positive; &lt; 0 means the linear model ignores a lift-off" causality="output" variability="continuous" initial="calculated" unit="N"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="14" dependencies="14"/>
    <Output valueReference="15" dependencies="15"/>
    <Output valueReference="16" dependencies="16"/>
    <Output valueReference="17" dependencies="17"/>
    <Output valueReference="18" dependencies="14 15 16 17"/>
    <Output valueReference="19" dependencies="12 13 14 15 16 17"/>
    <Output valueReference="20" dependencies="14 15 16 17"/>
    <Output valueReference="21" dependencies="12 14 15 16 17"/>
    <Output valueReference="22" dependencies="12 13 14 15 16 17"/>
    <ContinuousStateDerivative valueReference="16"/>
    <ContinuousStateDerivative valueReference="17"/>
    <ContinuousStateDerivative valueReference="18"/>
    <ContinuousStateDerivative valueReference="19"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
  </ModelStructure>
</fmiModelDescription>
