<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="QuarterCar"
  guid="{911930ee-cc54-acd3-f691-648add0cdda5}"
  description="Quarter car (lab experiment 3): sprung and unsprung mass on suspension and tyre spring-dampers, driven by the road height"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="QuarterCar"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <CoSimulation
    modelIdentifier="QuarterCar"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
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
    <Category name="logStatusError" description="Errors: the reason of every fmi2Error (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="ms" valueReference="1" description="Sprung mass (quarter of the body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="208"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="mu" valueReference="2" description="Unsprung mass (wheel, tyre, brake, half the suspension links)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="28"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="ks" valueReference="3" description="Suspension spring stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="18709"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="cs" valueReference="4" description="Suspension damping (shock absorber)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1300"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="kt" valueReference="5" description="Tyre vertical stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="127200"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="ct" valueReference="6" description="Tyre vertical damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="10"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="g" valueReference="7" description="Gravity, for the static part of F_tyre only (displacements are from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="zs0" valueReference="8" description="Initial sprung-mass displacement from static equilibrium" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="vs0" valueReference="9" description="Initial sprung-mass velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="zu0" valueReference="10" description="Initial unsprung-mass displacement from static equilibrium" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="vu0" valueReference="11" description="Initial unsprung-mass velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="zr" valueReference="12" description="Road height under the tyre (held over each communication step)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="zr_dot" valueReference="13" description="Road height rate seen by the tyre damper" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="zs" valueReference="14" description="Sprung-mass (body) displacement from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="zu" valueReference="15" description="Unsprung-mass (wheel) displacement from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="vs" valueReference="16" description="Sprung-mass velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="14"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="vu" valueReference="17" description="Unsprung-mass velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="15"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="acc_s" valueReference="18" description="Sprung-mass (body) acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="16"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="acc_u" valueReference="19" description="Unsprung-mass (wheel) acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="17"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="susp_travel" valueReference="20" description="Suspension travel zs - zu (positive: extension)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="tyre_defl" valueReference="21" description="Tyre deflection zu - zr (negative: compression beyond static)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="F_tyre" valueReference="22" description="Vertical tyre contact force incl. static load (ms+mu) g, compression positive; &lt; 0 means the linear model ignores a lift-off" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="14" dependencies="14"/>
      <Unknown index="15" dependencies="15"/>
      <Unknown index="16" dependencies="16"/>
      <Unknown index="17" dependencies="17"/>
      <Unknown index="18" dependencies="14 15 16 17"/>
      <Unknown index="19" dependencies="12 13 14 15 16 17"/>
      <Unknown index="20" dependencies="14 15 16 17"/>
      <Unknown index="21" dependencies="12 14 15 16 17"/>
      <Unknown index="22" dependencies="12 13 14 15 16 17"/>
    </Outputs>
    <Derivatives>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
