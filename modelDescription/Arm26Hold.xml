<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Arm26Hold"
  guid="{03f59fc5-ff0b-e155-35a6-76ce511b3c94}"
  description="arm26 (OpenSim) holding a dumbbell at the wrist, elbow flexion driven, shoulder locked"
  version="0.1.0"
  license="Code: MIT OR Apache-2.0. Model data in resources/: arm26.osim, under the licence shipped beside it in resources/"
  generationTool="aviator-neck 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="Arm26Hold"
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="criterion" valueReference="0" description="Load-sharing criterion: -1 the config&apos;s (sum-force-squared), 0 min max(F/F_max), 1 sum F^2, 2 sum (F/F_max)^2, 3 fatigue-weighted sum (F*F_i)^2" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="3" start="-1"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="internal_step" valueReference="1" description="Largest internal step: a communication step h is split into ceil(h / internal_step) equal steps [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="1.0" start="0.01"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="r_elbow_flex.angle_target" valueReference="2" description="Value of coordinate r_elbow_flex held, quasi-static, 0 to 2.26892803 [rad]" causality="input" variability="continuous">
      <Real unit="rad" min="0.0" max="2.26892803" start="0.0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="dumbbell.mass" valueReference="3" description="Mass held at (-0.0011, -0.23559, 0.0943) m on body r_ulna_radius_hand, in the model&apos;s gravity, 0 to 20 [kg]" causality="input" variability="continuous">
      <Real unit="kg" min="0.0" max="20.0" start="0.0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="r_elbow_flex.moment_required" valueReference="4" description="Generalized force about r_elbow_flex the muscles must supply: the model&apos;s and the loads&apos; weight at rest [N.m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="r_elbow_flex.moment_reserve" valueReference="5" description="Part of r_elbow_flex&apos;s required generalized force the muscles cannot supply (about 0 unless task_failed) [N.m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="TRIlong.force" valueReference="6" description="Force of TRIlong from load sharing [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="TRIlong.activation" valueReference="7" description="Activation of TRIlong, relative to the fresh muscle (Michaud et al. 2023 eq. 8) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="TRIlong.MA" valueReference="8" description="Fatigue model&apos;s active fraction MA of TRIlong [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="TRIlong.MR" valueReference="9" description="Fatigue model&apos;s resting fraction MR of TRIlong [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="TRIlong.MF" valueReference="10" description="Fatigue model&apos;s fatigued fraction MF of TRIlong [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="TRIlat.force" valueReference="11" description="Force of TRIlat from load sharing [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="TRIlat.activation" valueReference="12" description="Activation of TRIlat, relative to the fresh muscle (Michaud et al. 2023 eq. 8) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="TRIlat.MA" valueReference="13" description="Fatigue model&apos;s active fraction MA of TRIlat [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="TRIlat.MR" valueReference="14" description="Fatigue model&apos;s resting fraction MR of TRIlat [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="TRIlat.MF" valueReference="15" description="Fatigue model&apos;s fatigued fraction MF of TRIlat [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="TRImed.force" valueReference="16" description="Force of TRImed from load sharing [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0.0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="TRImed.activation" valueReference="17" description="Activation of TRImed, relative to the fresh muscle (Michaud et al. 2023 eq. 8) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="TRImed.MA" valueReference="18" description="Fatigue model&apos;s active fraction MA of TRImed [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="TRImed.MR" valueReference="19" description="Fatigue model&apos;s resting fraction MR of TRImed [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="TRImed.MF" valueReference="20" description="Fatigue model&apos;s fatigued fraction MF of TRImed [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="BIClong.force" valueReference="21" description="Force of BIClong from load sharing [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0.0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="BIClong.activation" valueReference="22" description="Activation of BIClong, relative to the fresh muscle (Michaud et al. 2023 eq. 8) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="BIClong.MA" valueReference="23" description="Fatigue model&apos;s active fraction MA of BIClong [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="BIClong.MR" valueReference="24" description="Fatigue model&apos;s resting fraction MR of BIClong [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="BIClong.MF" valueReference="25" description="Fatigue model&apos;s fatigued fraction MF of BIClong [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="BICshort.force" valueReference="26" description="Force of BICshort from load sharing [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0.0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="BICshort.activation" valueReference="27" description="Activation of BICshort, relative to the fresh muscle (Michaud et al. 2023 eq. 8) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="BICshort.MA" valueReference="28" description="Fatigue model&apos;s active fraction MA of BICshort [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="BICshort.MR" valueReference="29" description="Fatigue model&apos;s resting fraction MR of BICshort [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="BICshort.MF" valueReference="30" description="Fatigue model&apos;s fatigued fraction MF of BICshort [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="BRA.force" valueReference="31" description="Force of BRA from load sharing [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0.0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="BRA.activation" valueReference="32" description="Activation of BRA, relative to the fresh muscle (Michaud et al. 2023 eq. 8) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="BRA.MA" valueReference="33" description="Fatigue model&apos;s active fraction MA of BRA [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="BRA.MR" valueReference="34" description="Fatigue model&apos;s resting fraction MR of BRA [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="BRA.MF" valueReference="35" description="Fatigue model&apos;s fatigued fraction MF of BRA [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="task_failed" valueReference="36" description="A reserve carries load: the muscles cannot hold the targets with the loads" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5" dependencies="1 2 3 4"/>
      <Unknown index="6" dependencies="1 2 3 4"/>
      <Unknown index="7" dependencies="1 2 3 4"/>
      <Unknown index="8" dependencies="1 2 3 4"/>
      <Unknown index="9" dependencies="1 2 3 4"/>
      <Unknown index="10" dependencies="1 2 3 4"/>
      <Unknown index="11" dependencies="1 2 3 4"/>
      <Unknown index="12" dependencies="1 2 3 4"/>
      <Unknown index="13" dependencies="1 2 3 4"/>
      <Unknown index="14" dependencies="1 2 3 4"/>
      <Unknown index="15" dependencies="1 2 3 4"/>
      <Unknown index="16" dependencies="1 2 3 4"/>
      <Unknown index="17" dependencies="1 2 3 4"/>
      <Unknown index="18" dependencies="1 2 3 4"/>
      <Unknown index="19" dependencies="1 2 3 4"/>
      <Unknown index="20" dependencies="1 2 3 4"/>
      <Unknown index="21" dependencies="1 2 3 4"/>
      <Unknown index="22" dependencies="1 2 3 4"/>
      <Unknown index="23" dependencies="1 2 3 4"/>
      <Unknown index="24" dependencies="1 2 3 4"/>
      <Unknown index="25" dependencies="1 2 3 4"/>
      <Unknown index="26" dependencies="1 2 3 4"/>
      <Unknown index="27" dependencies="1 2 3 4"/>
      <Unknown index="28" dependencies="1 2 3 4"/>
      <Unknown index="29" dependencies="1 2 3 4"/>
      <Unknown index="30" dependencies="1 2 3 4"/>
      <Unknown index="31" dependencies="1 2 3 4"/>
      <Unknown index="32" dependencies="1 2 3 4"/>
      <Unknown index="33" dependencies="1 2 3 4"/>
      <Unknown index="34" dependencies="1 2 3 4"/>
      <Unknown index="35" dependencies="1 2 3 4"/>
      <Unknown index="36" dependencies="1 2 3 4"/>
      <Unknown index="37" dependencies="1 2 3 4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
