<abi-corpus version='2.1' architecture='elf-amd-x86_64' soname='libfcg.so.1'>
  <elf-needed>
    <dependency name='libassimp.so.5'/>
    <dependency name='libqhull_r.so.8.0'/>
    <dependency name='libstdc++.so.6'/>
    <dependency name='libm.so.6'/>
    <dependency name='libgcc_s.so.1'/>
    <dependency name='libc.so.6'/>
    <dependency name='ld-linux-x86-64.so.2'/>
  </elf-needed>
  <elf-function-symbols>
    <elf-symbol name='fcg_abi_version' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_last_error' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_load_options_init' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_bounds' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_center_of_mass' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_create' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_destroy' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_face_area' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_face_count' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_face_loop' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_face_loop_count' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_face_normal' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_face_piece' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_face_piece_count' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_face_triangles' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_last_error' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_load_file' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_load_memory' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_mesh_triangles' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_mesh_vertices' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_report' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_volume' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_warning' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_object_warning_count' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_plan_grasps' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_plan_options_init' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_plan_result_destroy' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_plan_result_grasp' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_plan_result_grasp_count' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_plan_result_last_error' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_plan_result_reason' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_plan_result_stats' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_score_contacts' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_score_contacts_on_faces' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_score_contacts_on_object' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_score_options_init' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_status_string' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_version' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fcg_version_string' version='FCG_1' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
  </elf-function-symbols>
  <abi-instr address-size='64' path='/work/main/libfcg/capi/capi_common.cpp' language='LANG_C_plus_plus_14'>
    <type-decl name='char' size-in-bits='8' id='a84c031d'/>
    <qualified-type-def type-id='a84c031d' const='yes' id='9b45d938'/>
    <pointer-type-def type-id='9b45d938' size-in-bits='64' id='80f4b756'/>
    <function-decl name='fcg_last_error' mangled-name='fcg_last_error' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_last_error@@FCG_1'>
      <return type-id='80f4b756'/>
    </function-decl>
  </abi-instr>
  <abi-instr address-size='64' path='/work/main/libfcg/capi/grasp.cpp' language='LANG_C_plus_plus_14'>
    <array-type-def dimensions='1' type-id='a0eb0f08' size-in-bits='256' id='ea094c0e'>
      <subrange length='4' type-id='f0981eeb' id='16fe7105'/>
    </array-type-def>
    <array-type-def dimensions='2' type-id='a0eb0f08' size-in-bits='768' id='1ee6a3cb'>
      <subrange length='4' type-id='f0981eeb' id='16fe7105'/>
      <subrange length='3' type-id='f0981eeb' id='56f209d2'/>
    </array-type-def>
    <class-decl name='fcg_grasp' size-in-bits='3200' is-struct='yes' visibility='default' id='b327c35b'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='type' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='faces' type-id='6f6d70c7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='force_closure' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='224'>
        <var-decl name='reserved0' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='points' type-id='1ee6a3cb' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1024'>
        <var-decl name='normals' type-id='1ee6a3cb' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1792'>
        <var-decl name='force_directions' type-id='1ee6a3cb' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2560'>
        <var-decl name='cone_half_angles' type-id='ea094c0e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2816'>
        <var-decl name='quality' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2880'>
        <var-decl name='q1' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2944'>
        <var-decl name='q2' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='3008'>
        <var-decl name='q3' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='3072'>
        <var-decl name='epsilon' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='3136'>
        <var-decl name='regulus_offset' type-id='a0eb0f08' visibility='default'/>
      </data-member>
    </class-decl>
    <class-decl name='fcg_plan_options' size-in-bits='896' is-struct='yes' visibility='default' id='c13f40d6'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='grasp_types' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='mu' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='max_face_sets_returned' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='160'>
        <var-decl name='cone_edges' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='edge_margin' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='has_center_of_mass' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='288'>
        <var-decl name='threads' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='center_of_mass' type-id='ea00fd49' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='512'>
        <var-decl name='time_budget_s' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='576'>
        <var-decl name='max_face_sets' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='640'>
        <var-decl name='progress' type-id='81d3de36' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='704'>
        <var-decl name='progress_payload' type-id='eaa32e2f' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='768'>
        <var-decl name='progress_interval_s' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='832'>
        <var-decl name='use_symmetry' type-id='8f92235e' visibility='default'/>
      </data-member>
    </class-decl>
    <class-decl name='fcg_plan_stats' size-in-bits='1344' is-struct='yes' visibility='default' id='c0b5a56b'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='complete' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='face_sets_total' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='face_sets_examined' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='orientation_ok' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='position_ok' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='concurrent_ok' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='verification_rejected' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='448'>
        <var-decl name='edge_margin' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='512'>
        <var-decl name='torque_scale' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='576'>
        <var-decl name='center_of_mass' type-id='ea00fd49' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='768'>
        <var-decl name='time_orientation_s' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='832'>
        <var-decl name='time_position_s' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='896'>
        <var-decl name='time_quality_s' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='960'>
        <var-decl name='time_contacts_s' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1024'>
        <var-decl name='time_verification_s' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1088'>
        <var-decl name='time_total_s' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1152'>
        <var-decl name='faces_excluded' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1216'>
        <var-decl name='face_sets_evaluated' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1280'>
        <var-decl name='symmetry_order' type-id='8f92235e' visibility='default'/>
      </data-member>
    </class-decl>
    <typedef-decl name='fcg_grasp' type-id='b327c35b' id='adee5a5c'/>
    <typedef-decl name='fcg_plan_options' type-id='c13f40d6' id='c01450fb'/>
    <typedef-decl name='fcg_plan_result' type-id='a51823f1' id='44ffe9e6'/>
    <typedef-decl name='fcg_plan_stats' type-id='c0b5a56b' id='eaf438b2'/>
    <typedef-decl name='fcg_progress_cb' type-id='d5604830' id='81d3de36'/>
    <array-type-def dimensions='1' type-id='8f92235e' size-in-bits='128' id='6f6d70c7'>
      <subrange length='4' type-id='f0981eeb' id='16fe7105'/>
    </array-type-def>
    <qualified-type-def type-id='c01450fb' const='yes' id='9e02684b'/>
    <pointer-type-def type-id='9e02684b' size-in-bits='64' id='1eca50b3'/>
    <qualified-type-def type-id='44ffe9e6' const='yes' id='83971136'/>
    <pointer-type-def type-id='83971136' size-in-bits='64' id='42cfef14'/>
    <pointer-type-def type-id='adee5a5c' size-in-bits='64' id='1a57165b'/>
    <pointer-type-def type-id='c01450fb' size-in-bits='64' id='f85e89ec'/>
    <pointer-type-def type-id='44ffe9e6' size-in-bits='64' id='9f6c1fd9'/>
    <pointer-type-def type-id='9f6c1fd9' size-in-bits='64' id='ea364b89'/>
    <pointer-type-def type-id='eaf438b2' size-in-bits='64' id='da5d350b'/>
    <pointer-type-def type-id='5140bca6' size-in-bits='64' id='d5604830'/>
    <class-decl name='fcg_plan_result' is-struct='yes' visibility='default' is-declaration-only='yes' id='a51823f1'/>
    <function-decl name='fcg_plan_options_init' mangled-name='fcg_plan_options_init' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_plan_options_init@@FCG_1'>
      <parameter type-id='f85e89ec' name='opts'/>
      <parameter type-id='b59d7dce' name='struct_size'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_plan_grasps' mangled-name='fcg_plan_grasps' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_plan_grasps@@FCG_1'>
      <parameter type-id='ea364b89' name='out'/>
      <parameter type-id='114d41e8' name='obj'/>
      <parameter type-id='1eca50b3' name='opts'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_plan_result_destroy' mangled-name='fcg_plan_result_destroy' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_plan_result_destroy@@FCG_1'>
      <parameter type-id='9f6c1fd9' name='result'/>
      <return type-id='48b5725f'/>
    </function-decl>
    <function-decl name='fcg_plan_result_last_error' mangled-name='fcg_plan_result_last_error' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_plan_result_last_error@@FCG_1'>
      <parameter type-id='42cfef14' name='result'/>
      <return type-id='80f4b756'/>
    </function-decl>
    <function-decl name='fcg_plan_result_reason' mangled-name='fcg_plan_result_reason' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_plan_result_reason@@FCG_1'>
      <parameter type-id='42cfef14' name='result'/>
      <return type-id='80f4b756'/>
    </function-decl>
    <function-decl name='fcg_plan_result_stats' mangled-name='fcg_plan_result_stats' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_plan_result_stats@@FCG_1'>
      <parameter type-id='da5d350b' name='out'/>
      <parameter type-id='42cfef14' name='result'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_plan_result_grasp_count' mangled-name='fcg_plan_result_grasp_count' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_plan_result_grasp_count@@FCG_1'>
      <parameter type-id='78c01427' name='out'/>
      <parameter type-id='42cfef14' name='result'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_plan_result_grasp' mangled-name='fcg_plan_result_grasp' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_plan_result_grasp@@FCG_1'>
      <parameter type-id='1a57165b' name='out'/>
      <parameter type-id='42cfef14' name='result'/>
      <parameter type-id='b59d7dce' name='index'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-type size-in-bits='64' id='5140bca6'>
      <parameter type-id='9c313c2d'/>
      <parameter type-id='9c313c2d'/>
      <parameter type-id='9c313c2d'/>
      <parameter type-id='a0eb0f08'/>
      <parameter type-id='eaa32e2f'/>
      <return type-id='95e97e5e'/>
    </function-type>
  </abi-instr>
  <abi-instr address-size='64' path='/work/main/libfcg/capi/object.cpp' language='LANG_C_plus_plus_14'>
    <type-decl name='double' size-in-bits='64' id='a0eb0f08'/>
    <enum-decl name='fcg_status' id='385a3feb'>
      <underlying-type type-id='9cac1fee'/>
      <enumerator name='FCG_OK' value='0'/>
      <enumerator name='FCG_E_INVALID_ARGUMENT' value='1'/>
      <enumerator name='FCG_E_OUT_OF_RANGE' value='2'/>
      <enumerator name='FCG_E_BUFFER_TOO_SMALL' value='3'/>
      <enumerator name='FCG_E_OUT_OF_MEMORY' value='4'/>
      <enumerator name='FCG_E_STRUCT_VERSION' value='5'/>
      <enumerator name='FCG_E_IO' value='10'/>
      <enumerator name='FCG_E_FORMAT' value='11'/>
      <enumerator name='FCG_E_NO_TRIANGLES' value='12'/>
      <enumerator name='FCG_E_NON_FINITE' value='13'/>
      <enumerator name='FCG_E_OPEN_MESH' value='14'/>
      <enumerator name='FCG_E_NON_MANIFOLD' value='15'/>
      <enumerator name='FCG_E_NON_ORIENTABLE' value='16'/>
      <enumerator name='FCG_E_MULTIPLE_BODIES' value='17'/>
      <enumerator name='FCG_E_DEGENERATE' value='18'/>
      <enumerator name='FCG_E_INTERNAL' value='99'/>
    </enum-decl>
    <class-decl name='fcg_load_options' size-in-bits='320' is-struct='yes' visibility='default' id='158d4685'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='bodies' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='weld_tolerance' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='coplanar_angle_rad' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='coplanar_distance' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='flags' type-id='8f92235e' visibility='default'/>
      </data-member>
    </class-decl>
    <class-decl name='fcg_mesh_report' size-in-bits='704' is-struct='yes' visibility='default' id='38924e28'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='bodies_found' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='input_vertices' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='input_triangles' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='vertices' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='triangles' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='degenerate_triangles' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='reoriented_triangles' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='448'>
        <var-decl name='dropped_triangles' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='512'>
        <var-decl name='inside_out' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='544'>
        <var-decl name='bodies_dropped' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='576'>
        <var-decl name='faces' type-id='9c313c2d' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='640'>
        <var-decl name='convex_pieces' type-id='9c313c2d' visibility='default'/>
      </data-member>
    </class-decl>
    <typedef-decl name='__uint32_t' type-id='f0981eec' id='62f1140c'/>
    <typedef-decl name='__uint64_t' type-id='f0981eeb' id='8910171f'/>
    <typedef-decl name='fcg_load_options' type-id='158d4685' id='f9be3084'/>
    <typedef-decl name='fcg_mesh_report' type-id='38924e28' id='159a9a6f'/>
    <typedef-decl name='fcg_object' type-id='b49b4883' id='2c8fca82'/>
    <typedef-decl name='fcg_status' type-id='385a3feb' id='79517917'/>
    <typedef-decl name='size_t' type-id='f0981eeb' id='b59d7dce'/>
    <typedef-decl name='uint32_t' type-id='62f1140c' id='8f92235e'/>
    <typedef-decl name='uint64_t' type-id='8910171f' id='9c313c2d'/>
    <type-decl name='unnamed-enum-underlying-type-32' is-anonymous='yes' size-in-bits='32' alignment-in-bits='32' id='9cac1fee'/>
    <type-decl name='unsigned int' size-in-bits='32' id='f0981eec'/>
    <type-decl name='unsigned long int' size-in-bits='64' id='f0981eeb'/>
    <pointer-type-def type-id='80f4b756' size-in-bits='64' id='7d3cd834'/>
    <qualified-type-def type-id='a0eb0f08' const='yes' id='c80c3491'/>
    <pointer-type-def type-id='c80c3491' size-in-bits='64' id='a6370261'/>
    <qualified-type-def type-id='f9be3084' const='yes' id='a1e25374'/>
    <pointer-type-def type-id='a1e25374' size-in-bits='64' id='35493cfa'/>
    <qualified-type-def type-id='2c8fca82' const='yes' id='30a88752'/>
    <pointer-type-def type-id='30a88752' size-in-bits='64' id='114d41e8'/>
    <qualified-type-def type-id='8f92235e' const='yes' id='b9930aae'/>
    <pointer-type-def type-id='b9930aae' size-in-bits='64' id='a6798dcc'/>
    <pointer-type-def type-id='a0eb0f08' size-in-bits='64' id='7408d286'/>
    <pointer-type-def type-id='f9be3084' size-in-bits='64' id='2196d7f5'/>
    <pointer-type-def type-id='159a9a6f' size-in-bits='64' id='4e2a7ade'/>
    <pointer-type-def type-id='2c8fca82' size-in-bits='64' id='7caac993'/>
    <pointer-type-def type-id='7caac993' size-in-bits='64' id='f9db8e3b'/>
    <pointer-type-def type-id='b59d7dce' size-in-bits='64' id='78c01427'/>
    <pointer-type-def type-id='8f92235e' size-in-bits='64' id='90421557'/>
    <pointer-type-def type-id='48b5725f' size-in-bits='64' id='eaa32e2f'/>
    <function-decl name='fcg_load_options_init' mangled-name='fcg_load_options_init' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_load_options_init@@FCG_1'>
      <parameter type-id='2196d7f5' name='opts'/>
      <parameter type-id='b59d7dce' name='struct_size'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_load_file' mangled-name='fcg_object_load_file' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_load_file@@FCG_1'>
      <parameter type-id='f9db8e3b' name='out'/>
      <parameter type-id='80f4b756' name='path'/>
      <parameter type-id='35493cfa' name='opts'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_load_memory' mangled-name='fcg_object_load_memory' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_load_memory@@FCG_1'>
      <parameter type-id='f9db8e3b' name='out'/>
      <parameter type-id='eaa32e2f' name='data'/>
      <parameter type-id='b59d7dce' name='size'/>
      <parameter type-id='80f4b756' name='format_hint'/>
      <parameter type-id='35493cfa' name='opts'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_create' mangled-name='fcg_object_create' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_create@@FCG_1'>
      <parameter type-id='f9db8e3b' name='out'/>
      <parameter type-id='a6370261' name='vertices'/>
      <parameter type-id='b59d7dce' name='num_vertices'/>
      <parameter type-id='a6798dcc' name='triangles'/>
      <parameter type-id='b59d7dce' name='num_triangles'/>
      <parameter type-id='35493cfa' name='opts'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_destroy' mangled-name='fcg_object_destroy' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_destroy@@FCG_1'>
      <parameter type-id='7caac993' name='obj'/>
      <return type-id='48b5725f'/>
    </function-decl>
    <function-decl name='fcg_object_last_error' mangled-name='fcg_object_last_error' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_last_error@@FCG_1'>
      <parameter type-id='114d41e8' name='obj'/>
      <return type-id='80f4b756'/>
    </function-decl>
    <function-decl name='fcg_object_report' mangled-name='fcg_object_report' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_report@@FCG_1'>
      <parameter type-id='4e2a7ade' name='out'/>
      <parameter type-id='114d41e8' name='obj'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_warning_count' mangled-name='fcg_object_warning_count' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_warning_count@@FCG_1'>
      <parameter type-id='78c01427' name='out'/>
      <parameter type-id='114d41e8' name='obj'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_warning' mangled-name='fcg_object_warning' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_warning@@FCG_1'>
      <parameter type-id='7d3cd834' name='out'/>
      <parameter type-id='114d41e8' name='obj'/>
      <parameter type-id='b59d7dce' name='index'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_volume' mangled-name='fcg_object_volume' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_volume@@FCG_1'>
      <parameter type-id='7408d286' name='out'/>
      <parameter type-id='114d41e8' name='obj'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_center_of_mass' mangled-name='fcg_object_center_of_mass' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_center_of_mass@@FCG_1'>
      <parameter type-id='7408d286' name='out'/>
      <parameter type-id='114d41e8' name='obj'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_bounds' mangled-name='fcg_object_bounds' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_bounds@@FCG_1'>
      <parameter type-id='7408d286' name='out_min'/>
      <parameter type-id='7408d286' name='out_max'/>
      <parameter type-id='114d41e8' name='obj'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_face_count' mangled-name='fcg_object_face_count' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_face_count@@FCG_1'>
      <parameter type-id='78c01427' name='out'/>
      <parameter type-id='114d41e8' name='obj'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_face_normal' mangled-name='fcg_object_face_normal' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_face_normal@@FCG_1'>
      <parameter type-id='7408d286' name='out'/>
      <parameter type-id='114d41e8' name='obj'/>
      <parameter type-id='b59d7dce' name='face'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_face_area' mangled-name='fcg_object_face_area' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_face_area@@FCG_1'>
      <parameter type-id='7408d286' name='out'/>
      <parameter type-id='114d41e8' name='obj'/>
      <parameter type-id='b59d7dce' name='face'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_face_loop_count' mangled-name='fcg_object_face_loop_count' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_face_loop_count@@FCG_1'>
      <parameter type-id='78c01427' name='out'/>
      <parameter type-id='114d41e8' name='obj'/>
      <parameter type-id='b59d7dce' name='face'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_face_loop' mangled-name='fcg_object_face_loop' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_face_loop@@FCG_1'>
      <parameter type-id='7408d286' name='out_points'/>
      <parameter type-id='78c01427' name='out_count'/>
      <parameter type-id='114d41e8' name='obj'/>
      <parameter type-id='b59d7dce' name='face'/>
      <parameter type-id='b59d7dce' name='loop'/>
      <parameter type-id='b59d7dce' name='capacity'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_face_piece_count' mangled-name='fcg_object_face_piece_count' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_face_piece_count@@FCG_1'>
      <parameter type-id='78c01427' name='out'/>
      <parameter type-id='114d41e8' name='obj'/>
      <parameter type-id='b59d7dce' name='face'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_face_piece' mangled-name='fcg_object_face_piece' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_face_piece@@FCG_1'>
      <parameter type-id='7408d286' name='out_points'/>
      <parameter type-id='78c01427' name='out_count'/>
      <parameter type-id='114d41e8' name='obj'/>
      <parameter type-id='b59d7dce' name='face'/>
      <parameter type-id='b59d7dce' name='piece'/>
      <parameter type-id='b59d7dce' name='capacity'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_face_triangles' mangled-name='fcg_object_face_triangles' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_face_triangles@@FCG_1'>
      <parameter type-id='90421557' name='out_ids'/>
      <parameter type-id='78c01427' name='out_count'/>
      <parameter type-id='114d41e8' name='obj'/>
      <parameter type-id='b59d7dce' name='face'/>
      <parameter type-id='b59d7dce' name='capacity'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_mesh_vertices' mangled-name='fcg_object_mesh_vertices' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_mesh_vertices@@FCG_1'>
      <parameter type-id='7408d286' name='out_points'/>
      <parameter type-id='78c01427' name='out_count'/>
      <parameter type-id='114d41e8' name='obj'/>
      <parameter type-id='b59d7dce' name='capacity'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_object_mesh_triangles' mangled-name='fcg_object_mesh_triangles' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_object_mesh_triangles@@FCG_1'>
      <parameter type-id='90421557' name='out_indices'/>
      <parameter type-id='78c01427' name='out_count'/>
      <parameter type-id='114d41e8' name='obj'/>
      <parameter type-id='b59d7dce' name='capacity'/>
      <return type-id='79517917'/>
    </function-decl>
    <class-decl name='fcg_object' is-struct='yes' visibility='default' is-declaration-only='yes' id='b49b4883'/>
  </abi-instr>
  <abi-instr address-size='64' path='/work/main/libfcg/capi/score.cpp' language='LANG_C_plus_plus_14'>
    <array-type-def dimensions='1' type-id='a0eb0f08' size-in-bits='192' id='ea00fd49'>
      <subrange length='3' type-id='f0981eeb' id='56f209d2'/>
    </array-type-def>
    <class-decl name='fcg_contact_score' size-in-bits='384' is-struct='yes' visibility='default' id='64394825'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='force_closure' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='epsilon' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='torque_scale' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='center_of_mass' type-id='ea00fd49' visibility='default'/>
      </data-member>
    </class-decl>
    <class-decl name='fcg_score_options' size-in-bits='448' is-struct='yes' visibility='default' id='c1fff247'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='cone_edges' type-id='8f92235e' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='mu' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='center_of_mass' type-id='ea00fd49' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='torque_scale' type-id='a0eb0f08' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='has_center_of_mass' type-id='8f92235e' visibility='default'/>
      </data-member>
    </class-decl>
    <typedef-decl name='fcg_contact_score' type-id='64394825' id='3f8a7f56'/>
    <typedef-decl name='fcg_score_options' type-id='c1fff247' id='c4040648'/>
    <qualified-type-def type-id='c4040648' const='yes' id='81dd2898'/>
    <pointer-type-def type-id='81dd2898' size-in-bits='64' id='21271036'/>
    <pointer-type-def type-id='3f8a7f56' size-in-bits='64' id='120af135'/>
    <pointer-type-def type-id='c4040648' size-in-bits='64' id='12d3766f'/>
    <function-decl name='fcg_score_options_init' mangled-name='fcg_score_options_init' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_score_options_init@@FCG_1'>
      <parameter type-id='12d3766f' name='opts'/>
      <parameter type-id='b59d7dce' name='struct_size'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_score_contacts' mangled-name='fcg_score_contacts' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_score_contacts@@FCG_1'>
      <parameter type-id='120af135' name='out'/>
      <parameter type-id='a6370261' name='points'/>
      <parameter type-id='a6370261' name='normals'/>
      <parameter type-id='21271036' name='opts'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_score_contacts_on_object' mangled-name='fcg_score_contacts_on_object' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_score_contacts_on_object@@FCG_1'>
      <parameter type-id='120af135' name='out'/>
      <parameter type-id='90421557' name='out_faces'/>
      <parameter type-id='114d41e8' name='obj'/>
      <parameter type-id='a6370261' name='points'/>
      <parameter type-id='21271036' name='opts'/>
      <return type-id='79517917'/>
    </function-decl>
    <function-decl name='fcg_score_contacts_on_faces' mangled-name='fcg_score_contacts_on_faces' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_score_contacts_on_faces@@FCG_1'>
      <parameter type-id='120af135' name='out'/>
      <parameter type-id='114d41e8' name='obj'/>
      <parameter type-id='a6370261' name='points'/>
      <parameter type-id='a6798dcc' name='faces'/>
      <parameter type-id='21271036' name='opts'/>
      <return type-id='79517917'/>
    </function-decl>
  </abi-instr>
  <abi-instr address-size='64' path='/work/main/libfcg/capi/status.cpp' language='LANG_C_plus_plus_14'>
    <type-decl name='int' size-in-bits='32' id='95e97e5e'/>
    <function-decl name='fcg_status_string' mangled-name='fcg_status_string' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_status_string@@FCG_1'>
      <parameter type-id='95e97e5e' name='status'/>
      <return type-id='80f4b756'/>
    </function-decl>
  </abi-instr>
  <abi-instr address-size='64' path='/work/main/libfcg/capi/version.cpp' language='LANG_C_plus_plus_14'>
    <pointer-type-def type-id='95e97e5e' size-in-bits='64' id='7292109c'/>
    <type-decl name='void' id='48b5725f'/>
    <function-decl name='fcg_version_string' mangled-name='fcg_version_string' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_version_string@@FCG_1'>
      <return type-id='80f4b756'/>
    </function-decl>
    <function-decl name='fcg_version' mangled-name='fcg_version' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_version@@FCG_1'>
      <parameter type-id='7292109c' name='major'/>
      <parameter type-id='7292109c' name='minor'/>
      <parameter type-id='7292109c' name='patch'/>
      <return type-id='48b5725f'/>
    </function-decl>
    <function-decl name='fcg_abi_version' mangled-name='fcg_abi_version' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='fcg_abi_version@@FCG_1'>
      <return type-id='95e97e5e'/>
    </function-decl>
  </abi-instr>
</abi-corpus>
