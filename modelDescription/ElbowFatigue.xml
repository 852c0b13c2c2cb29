<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="ElbowFatigue"
  guid="{9dfc432e-22c2-347e-847e-134d4c96c696}"
  description="Fatigable elbow of Michaud et al. 2023 (2M, 7M or 14M, arm model: Right): a load held at the hand at a set elbow angle, muscle forces and activations by static optimisation, 3CCr fatigue, the available maximum elbow moment and task failure"
  version="0.1.0"
  license="Code: MIT OR Apache-2.0. Model data in resources/: MoBL-ARMS 41 (Saul et al. 2015, McFarland et al. 2019), BSD 3-Clause non-commercial, see resources/LICENSE-BSD-3-Clause-NonCommercial.txt; cite as resources/SOURCE.md says"
  generationTool="aviator-neck 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="ElbowFatigue"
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
    <Unit name="1/s">
      <BaseUnit s="-1"/>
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
    <ScalarVariable name="model" valueReference="0" description="Which model of Michaud et al. 2023: 0 2M (one flexor and one extensor lumped from the seven muscles; each muscle&apos;s outputs are its group&apos;s, the force shared by F0), 1 7M (the seven MoBL-ARMS 41 muscles), 2 14M (each muscle split into fibre groups A and B, eqs. 22-24)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="criterion" valueReference="1" description="Load-sharing criterion: -1 the paper&apos;s (sum F^2 for 2M and 7M, the fatigue-weighted eq. 24 for 14M), 0 min max(F/F_max), 1 sum F^2, 2 sum (F/F_max)^2, 3 fatigue-weighted sum (F*F_i)^2" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="3" start="-1"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="fatigue.F" valueReference="2" description="2M and 7M: fatigue rate F of every actuator&apos;s 3CCr, calibrated on the synthetic subject (docs/elbow.md) [1/s]; 14M uses its calibrated groups A and B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-5" max="1.0" start="0.0097"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="fatigue.R" valueReference="3" description="2M and 7M: recovery rate R of every actuator&apos;s 3CCr [1/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-6" max="1.0" start="0.00094"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="fatigue.r" valueReference="4" description="2M and 7M: rest multiplier r of every actuator&apos;s 3CCr (recovery r*R while the target load is 0) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="100.0" start="15.0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="internal_step" valueReference="5" description="Largest internal step: a communication step h is split into ceil(h / internal_step) equal steps [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="0.1" start="0.01"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="hand_load.mass" valueReference="6" description="Mass held at the hand&apos;s centre of mass (a dumbbell), in the model&apos;s gravity, 0 to 50 [kg]" causality="input" variability="continuous">
      <Real unit="kg" min="0.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="elbow.angle_target" valueReference="7" description="Elbow flexion held, quasi-static (0 full extension, 2.269); the other coordinates at the paper&apos;s posture, upper arm horizontal forward [rad]" causality="input" variability="continuous">
      <Real unit="rad" min="0.0" max="2.269" start="0.8726646259971648"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="elbow.moment_required" valueReference="8" description="Elbow flexion moment the muscles must supply: forearm, hand and hand load at rest [N.m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="elbow.moment_available" valueReference="9" description="Available maximum elbow flexion moment: flexors at their fatigued F_max, extensors passive (eqs. 9, 21) [N.m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="elbow.moment_reserve" valueReference="10" description="Part of the required moment the muscles cannot supply (0 unless task_failed) [N.m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="TRIlong.force" valueReference="11" description="Force of TRIlong from load sharing (14M: groups A + B; 2M: its group&apos;s, shared by F0) [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="TRIlong.activation" valueReference="12" description="Activation of TRIlong, relative to the fresh muscle (eq. 8) (2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="TRIlong.MA" valueReference="13" description="3CCr active fraction MA of TRIlong (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="TRIlong.MR" valueReference="14" description="3CCr resting fraction MR of TRIlong (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="TRIlong.MF" valueReference="15" description="3CCr fatigued fraction MF of TRIlong (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="TRIlat.force" valueReference="16" description="Force of TRIlat from load sharing (14M: groups A + B; 2M: its group&apos;s, shared by F0) [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0.0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="TRIlat.activation" valueReference="17" description="Activation of TRIlat, relative to the fresh muscle (eq. 8) (2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="TRIlat.MA" valueReference="18" description="3CCr active fraction MA of TRIlat (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="TRIlat.MR" valueReference="19" description="3CCr resting fraction MR of TRIlat (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="TRIlat.MF" valueReference="20" description="3CCr fatigued fraction MF of TRIlat (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="TRImed.force" valueReference="21" description="Force of TRImed from load sharing (14M: groups A + B; 2M: its group&apos;s, shared by F0) [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0.0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="TRImed.activation" valueReference="22" description="Activation of TRImed, relative to the fresh muscle (eq. 8) (2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="TRImed.MA" valueReference="23" description="3CCr active fraction MA of TRImed (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="TRImed.MR" valueReference="24" description="3CCr resting fraction MR of TRImed (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="TRImed.MF" valueReference="25" description="3CCr fatigued fraction MF of TRImed (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="BIClong.force" valueReference="26" description="Force of BIClong from load sharing (14M: groups A + B; 2M: its group&apos;s, shared by F0) [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0.0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="BIClong.activation" valueReference="27" description="Activation of BIClong, relative to the fresh muscle (eq. 8) (2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="BIClong.MA" valueReference="28" description="3CCr active fraction MA of BIClong (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="BIClong.MR" valueReference="29" description="3CCr resting fraction MR of BIClong (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="BIClong.MF" valueReference="30" description="3CCr fatigued fraction MF of BIClong (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="BICshort.force" valueReference="31" description="Force of BICshort from load sharing (14M: groups A + B; 2M: its group&apos;s, shared by F0) [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0.0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="BICshort.activation" valueReference="32" description="Activation of BICshort, relative to the fresh muscle (eq. 8) (2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="BICshort.MA" valueReference="33" description="3CCr active fraction MA of BICshort (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="BICshort.MR" valueReference="34" description="3CCr resting fraction MR of BICshort (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="BICshort.MF" valueReference="35" description="3CCr fatigued fraction MF of BICshort (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="BRA.force" valueReference="36" description="Force of BRA from load sharing (14M: groups A + B; 2M: its group&apos;s, shared by F0) [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0.0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="BRA.activation" valueReference="37" description="Activation of BRA, relative to the fresh muscle (eq. 8) (2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="BRA.MA" valueReference="38" description="3CCr active fraction MA of BRA (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="BRA.MR" valueReference="39" description="3CCr resting fraction MR of BRA (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="BRA.MF" valueReference="40" description="3CCr fatigued fraction MF of BRA (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="BRD.force" valueReference="41" description="Force of BRD from load sharing (14M: groups A + B; 2M: its group&apos;s, shared by F0) [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0.0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="BRD.activation" valueReference="42" description="Activation of BRD, relative to the fresh muscle (eq. 8) (2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="BRD.MA" valueReference="43" description="3CCr active fraction MA of BRD (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="BRD.MR" valueReference="44" description="3CCr resting fraction MR of BRD (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="BRD.MF" valueReference="45" description="3CCr fatigued fraction MF of BRD (14M: phi*A + (1 - phi)*B; 2M: its group&apos;s) [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="elbow.reaction.force.x" valueReference="46" description="Elbow (humero-ulnar joint) reaction: force of the humerus on the forearm, x of the humerus&apos;s axes (MoBL-ARMS 41 humerus frame: y along the upper arm toward the shoulder, so -y presses the joint; at the paper&apos;s posture x is up, z horizontal), balancing the forearm&apos;s and hand&apos;s weight, the hand load and the muscle forces along the model&apos;s paths [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="elbow.reaction.force.y" valueReference="47" description="Elbow (humero-ulnar joint) reaction: force of the humerus on the forearm, y of the humerus&apos;s axes (MoBL-ARMS 41 humerus frame: y along the upper arm toward the shoulder, so -y presses the joint; at the paper&apos;s posture x is up, z horizontal), balancing the forearm&apos;s and hand&apos;s weight, the hand load and the muscle forces along the model&apos;s paths [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="elbow.reaction.force.z" valueReference="48" description="Elbow (humero-ulnar joint) reaction: force of the humerus on the forearm, z of the humerus&apos;s axes (MoBL-ARMS 41 humerus frame: y along the upper arm toward the shoulder, so -y presses the joint; at the paper&apos;s posture x is up, z horizontal), balancing the forearm&apos;s and hand&apos;s weight, the hand load and the muscle forces along the model&apos;s paths [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="elbow.reaction.moment.x" valueReference="49" description="Elbow reaction: moment of the humerus on the forearm about the joint centre, x of the humerus&apos;s axes; its part about the flexion axis is what the muscle forces along the model&apos;s paths leave unbalanced (the reserve, and the calibrated moment arms&apos; difference from the paths&apos;) [N.m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="elbow.reaction.moment.y" valueReference="50" description="Elbow reaction: moment of the humerus on the forearm about the joint centre, y of the humerus&apos;s axes; its part about the flexion axis is what the muscle forces along the model&apos;s paths leave unbalanced (the reserve, and the calibrated moment arms&apos; difference from the paths&apos;) [N.m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="elbow.reaction.moment.z" valueReference="51" description="Elbow reaction: moment of the humerus on the forearm about the joint centre, z of the humerus&apos;s axes; its part about the flexion axis is what the muscle forces along the model&apos;s paths leave unbalanced (the reserve, and the calibrated moment arms&apos; difference from the paths&apos;) [N.m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="task_failed" valueReference="52" description="The available maximum elbow moment is below the required one: the static hold&apos;s failure (Michaud et al. 2023 sec. 3.1)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
