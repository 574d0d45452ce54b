<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ko_KR" sourcelanguage="en">
<context>
    <name>nesy::widgets::ActionBar</name>
    <message>
        <source>Action bar</source>
        <translation>작업 막대</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::ActionRegistry</name>
    <message>
        <source>Not available yet: arrives with the pipeline.</source>
        <translation>아직 사용할 수 없습니다: 파이프라인과 함께 제공됩니다.</translation>
    </message>
    <message>
        <source>Describe</source>
        <translation>설명</translation>
    </message>
    <message>
        <source>Describe the scene: the LLM writes what it sees in the camera image.</source>
        <translation>장면 설명: LLM이 카메라 영상에서 보이는 것을 글로 씁니다.</translation>
    </message>
    <message>
        <source>Formulate</source>
        <translation>정식화</translation>
    </message>
    <message>
        <source>Formulate the problem: the LLM writes problem PDDL from the description and the goal.</source>
        <translation>문제 정식화: LLM이 장면 설명과 목표로부터 문제 PDDL을 작성합니다.</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>계획</translation>
    </message>
    <message>
        <source>Plan: the symbolic planner solves the problem.</source>
        <translation>계획: 기호 계획기가 문제를 풉니다.</translation>
    </message>
    <message>
        <source>Translate</source>
        <translation>변환</translation>
    </message>
    <message>
        <source>Translate the plan into a robot program.</source>
        <translation>계획을 로봇 프로그램으로 변환합니다.</translation>
    </message>
    <message>
        <source>Dry-run</source>
        <translation>모의 실행</translation>
    </message>
    <message>
        <source>Dry-run the program in simulation.</source>
        <translation>프로그램을 시뮬레이션에서 모의 실행합니다.</translation>
    </message>
    <message>
        <source>Approve</source>
        <translation>승인</translation>
    </message>
    <message>
        <source>Approve the plan, the program and the dry-run result for dispatch.</source>
        <translation>계획, 프로그램, 모의 실행 결과를 실행하도록 승인합니다.</translation>
    </message>
    <message>
        <source>Dispatch</source>
        <translation>실행</translation>
    </message>
    <message>
        <source>Dispatch the approved program to the arms.</source>
        <translation>승인된 프로그램을 로봇 팔로 보내 실행합니다.</translation>
    </message>
    <message>
        <source>Replan</source>
        <translation>재계획</translation>
    </message>
    <message>
        <source>Replan: send the last failure back to the LLM and repeat the failed stage.</source>
        <translation>재계획: 마지막 실패를 LLM에 되돌려 보내고 실패한 단계를 다시 수행합니다.</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>정지</translation>
    </message>
    <message>
        <source>Stop both arms now (Esc). Always available.</source>
        <translation>두 팔을 즉시 정지합니다 (Esc). 항상 사용할 수 있습니다.</translation>
    </message>
    <message>
        <source>Not available yet: arrives with the session file format.</source>
        <translation>아직 사용할 수 없습니다: 세션 파일 형식과 함께 제공됩니다.</translation>
    </message>
    <message>
        <source>&amp;Open Session…</source>
        <translation>세션 열기(&amp;O)…</translation>
    </message>
    <message>
        <source>&amp;Save Session</source>
        <translation>세션 저장(&amp;S)</translation>
    </message>
    <message>
        <source>Save Session &amp;As…</source>
        <translation>다른 이름으로 세션 저장(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>종료(&amp;Q)</translation>
    </message>
    <message>
        <source>Quit NeSyPlan</source>
        <translation>NeSyPlan 종료</translation>
    </message>
    <message>
        <source>&amp;Reset Layout</source>
        <translation>배치 초기화(&amp;R)</translation>
    </message>
    <message>
        <source>Put every dock back where it starts</source>
        <translation>모든 도킹 창을 처음 위치로 되돌립니다</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::AttemptsDock</name>
    <message>
        <source>Attempts</source>
        <translation>시도 기록</translation>
    </message>
    <message>
        <source>#</source>
        <translation>번호</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>단계</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>결과</translation>
    </message>
    <message>
        <source>Detail</source>
        <translation>세부 내용</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::CameraDock</name>
    <message>
        <source>Not available yet: arrives with perception.</source>
        <translation>아직 사용할 수 없습니다: 인식 기능과 함께 제공됩니다.</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>카메라</translation>
    </message>
    <message>
        <source>No camera frame</source>
        <translation>카메라 영상 없음</translation>
    </message>
    <message>
        <source>The camera image with detection boxes and labels appears here.</source>
        <translation>검출 상자와 레이블이 표시된 카메라 영상이 여기에 나타납니다.</translation>
    </message>
    <message>
        <source>Masks</source>
        <translation>마스크</translation>
    </message>
    <message>
        <source>Depth</source>
        <translation>깊이</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::DiagnosticsDock</name>
    <message>
        <source>Diagnostics</source>
        <translation>진단</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>심각도</translation>
    </message>
    <message>
        <source>Code</source>
        <translation>코드</translation>
    </message>
    <message>
        <source>Location</source>
        <translation>위치</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>메시지</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::DomainDock</name>
    <message>
        <source>Domain</source>
        <translation>도메인</translation>
    </message>
    <message>
        <source>Could not read the domain file %1: %2</source>
        <translation>도메인 파일 %1을(를) 읽을 수 없습니다: %2</translation>
    </message>
    <message>
        <source>No domain</source>
        <translation>도메인 없음</translation>
    </message>
    <message>
        <source>domain %1 · actions: %2 · predicates: %3 · %4</source>
        <translation>도메인 %1 · 동작: %2 · 술어: %3 · %4</translation>
    </message>
    <message>
        <source>%1 · does not parse</source>
        <translation>%1 · 구문 분석 실패</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::GoalDock</name>
    <message>
        <source>Goal</source>
        <translation>목표</translation>
    </message>
    <message>
        <source>e.g. Stack the red block on the green block</source>
        <translation>예: 빨간 블록을 초록 블록 위에 쌓기</translation>
    </message>
    <message>
        <source>What the arms should achieve, in plain words. Press Return to submit.</source>
        <translation>로봇 팔이 이루어야 할 목표를 평범한 말로 적으십시오. Enter 키로 제출합니다.</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::MainWindow</name>
    <message>
        <source>Stop requested: no arms are connected.</source>
        <translation>정지 요청됨: 연결된 로봇 팔이 없습니다.</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>제목 없음</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>파일(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>실행(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>보기(&amp;V)</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::OperatorStatusBar</name>
    <message>
        <source>LLM: not configured</source>
        <translation>LLM: 설정되지 않음</translation>
    </message>
    <message>
        <source>Planner: A* + LM-cut</source>
        <translation>계획기: A* + LM-cut</translation>
    </message>
    <message>
        <source>Last call: —</source>
        <translation>마지막 호출: —</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>준비됨</translation>
    </message>
    <message>
        <source>LLM: %1</source>
        <translation>LLM: %1</translation>
    </message>
    <message>
        <source>Planner: %1</source>
        <translation>계획기: %1</translation>
    </message>
    <message>
        <source>%1 tokens</source>
        <translation>토큰 %1개</translation>
    </message>
    <message>
        <source>Last call: %1 s</source>
        <translation>마지막 호출: %1초</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::PlanTimelineDock</name>
    <message>
        <source>Plan timeline</source>
        <translation>계획 타임라인</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::PlanTimelineView</name>
    <message>
        <source>left arm</source>
        <translation>왼팔</translation>
    </message>
    <message>
        <source>right arm</source>
        <translation>오른팔</translation>
    </message>
    <message>
        <source>No plan yet: each planned action appears here as a block on its arm&apos;s lane.</source>
        <translation>아직 계획이 없습니다: 계획된 각 동작이 해당 팔의 레인에 블록으로 나타납니다.</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::ProblemPddlDock</name>
    <message>
        <source>Problem PDDL</source>
        <translation>문제 PDDL</translation>
    </message>
    <message>
        <source>The problem PDDL appears here after Formulate. You can also type or paste one.</source>
        <translation>정식화 후 문제 PDDL이 여기에 나타납니다. 직접 입력하거나 붙여 넣을 수도 있습니다.</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::ProgramDock</name>
    <message>
        <source>Program</source>
        <translation>프로그램</translation>
    </message>
    <message>
        <source>The robot program appears here after Translate.</source>
        <translation>변환 후 로봇 프로그램이 여기에 나타납니다.</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::SceneDescriptionDock</name>
    <message>
        <source>Scene description</source>
        <translation>장면 설명</translation>
    </message>
    <message>
        <source>The LLM&apos;s description of the scene appears here after Describe. You can edit it before Formulate.</source>
        <translation>설명 단계 후 LLM이 쓴 장면 설명이 여기에 나타납니다. 정식화 전에 편집할 수 있습니다.</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::SceneViewPlaceholder</name>
    <message>
        <source>left arm</source>
        <translation>왼팔</translation>
    </message>
    <message>
        <source>right arm</source>
        <translation>오른팔</translation>
    </message>
    <message>
        <source>3D view</source>
        <translation>3D 보기</translation>
    </message>
    <message>
        <source>Arms, table, blocks and planned trajectories appear here (issues 6 and 9).</source>
        <translation>로봇 팔, 테이블, 블록과 계획된 궤적이 여기에 나타납니다 (이슈 6, 9).</translation>
    </message>
    <message>
        <source>Preview only: not connected to a scene</source>
        <translation>미리 보기 전용: 장면에 연결되지 않음</translation>
    </message>
</context>
</TS>
