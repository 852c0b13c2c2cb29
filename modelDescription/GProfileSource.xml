<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="GProfileSource"
  guid="{02d9276b-8fe9-c203-2e64-89338c7fc74c}"
  description="Aircraft +Gz profile source for AviatorNeck: a constant, the idealized 300 s aerial-combat profile or Burton&apos;s SACM, output as the load factor at the seat (aircraft body axes)"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="aviator-neck 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="GProfileSource"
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
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="g">
      <BaseUnit m="1" s="-2" factor="9.80665"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages returned with fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages returned with fmi2Discard (a step that could not be completed)"/>
    <Category name="logStatusError" description="Messages returned with fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Messages returned with fmi2Fatal (always logged)"/>
    <Category name="logSolver" description="Solver diagnostics: internal steps and load-sharing solver status"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="300.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="profile" valueReference="0" description="Which +Gz profile: 0 constant (constant_gz), 1 the idealized 300 s aerial-combat profile of the study (1 to 7.5 G), 2 Burton 1980&apos;s simulated aerial combat manoeuvre (90 s, peaks 10, 8, 6 G); held at its last value after its end" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="constant_gz" valueReference="1" description="+Gz of the constant profile (profile = 0), head-to-foot, eyeballs down positive [g]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g" min="-15.0" max="15.0" start="1.0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="scale" valueReference="2" description="Factor on the profile&apos;s +Gz; the scaled profile must stay within +-15 g [1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="load_factor_x" valueReference="3" description="Constant load factor along aircraft x (forward), output as load_factor.x [g]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g" min="-15.0" max="15.0" start="0.0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="load_factor_y" valueReference="4" description="Constant load factor along aircraft y (right), output as load_factor.y [g]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g" min="-15.0" max="15.0" start="0.0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="load_factor.x" valueReference="5" description="Load factor at the seat (specific force / standard gravity), aircraft body axis x (forward), as AviatorNeck&apos;s input load_factor.x [g]" causality="output" variability="continuous" initial="calculated">
      <Real unit="g" min="-15.0" max="15.0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="load_factor.y" valueReference="6" description="Load factor at the seat (specific force / standard gravity), aircraft body axis y (right), as AviatorNeck&apos;s input load_factor.y [g]" causality="output" variability="continuous" initial="calculated">
      <Real unit="g" min="-15.0" max="15.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="load_factor.z" valueReference="7" description="Load factor at the seat (specific force / standard gravity), aircraft body axis z (down; -1 in level flight), as AviatorNeck&apos;s input load_factor.z [g]" causality="output" variability="continuous" initial="calculated">
      <Real unit="g" min="-15.0" max="15.0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="gz" valueReference="8" description="+Gz of the profile at the FMU&apos;s time, scaled: -load_factor.z [g]" causality="output" variability="continuous" initial="calculated">
      <Real unit="g" min="-15.0" max="15.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6" dependencies="1 2 3 4 5"/>
      <Unknown index="7" dependencies="1 2 3 4 5"/>
      <Unknown index="8" dependencies="1 2 3 4 5"/>
      <Unknown index="9" dependencies="1 2 3 4 5"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
