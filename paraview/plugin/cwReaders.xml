<!-- The model reader (io/vtkCwModelReader.h) as a ParaView reader: File > Open of a Slicer scene,
     a glTF, VRML or OFF file, and the Sources menu for any format cw::ReadModel reads
     (io/README.md: OBJ, PLY, STL, legacy VTK, VTP, atlasStructure.json, a folder). -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="CutawayModelReader" class="vtkCwModelReader" label="Cutaway Model Reader">
      <Documentation
        short_help="Reads a multi-part model as Cutaway does."
        long_help="Reads a model (every format and folder cutaway reads) into a partitioned dataset collection, one triangle polydata per part, named, coloured and grouped.">
        The model as cw::ReadModel returns it (cutaway info, cut, expose read the same): one
        partition per part, its name the partition's NAME metadata, its colour the field-data
        array Color, its display name the string array DisplayName, groups in the data
        assembly. Polygons and strips are triangulated, degenerate triangles removed (a
        warning), NaN coordinates and out-of-range indices are errors naming the file and the
        part. Warnings are in the field-data string array CutawayReadWarnings.
      </Documentation>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>
          The model file, or a folder of part files (an Open Anatomy atlas folder with its
          atlasStructure.json, or meshes one part per file). Default none.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfThreads"
                         command="SetNumberOfThreads"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="64" />
        <Documentation>
          Threads reading a scene's or a folder's files and validating the parts: 0 (default)
          the machine's cores, at most 4; 1 serial. Range [0, 64]. The model is the same
          whatever the count.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="mrml glb gltf wrl off"
                       file_description="Cutaway multi-part model (Slicer scene, glTF, VRML, OFF)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
