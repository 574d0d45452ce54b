<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ko_KR" sourcelanguage="en">
<context>
    <name>Stage</name>
    <message>
        <source>perceive</source>
        <translation>인식</translation>
    </message>
    <message>
        <source>describe</source>
        <translation>설명</translation>
    </message>
    <message>
        <source>formulate</source>
        <translation>정식화</translation>
    </message>
    <message>
        <source>check</source>
        <translation>검사</translation>
    </message>
    <message>
        <source>plan</source>
        <translation>계획</translation>
    </message>
    <message>
        <source>translate</source>
        <translation>변환</translation>
    </message>
    <message>
        <source>check-code</source>
        <translation>코드 검사</translation>
    </message>
    <message>
        <source>dry-run</source>
        <translation>모의 실행</translation>
    </message>
    <message>
        <source>approve</source>
        <translation>승인</translation>
    </message>
    <message>
        <source>dispatch</source>
        <translation>전송</translation>
    </message>
</context>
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
        <translation>계획, 프로그램, 모의 실행 결과를 전송할 수 있도록 승인합니다.</translation>
    </message>
    <message>
        <source>Dispatch</source>
        <translation>전송</translation>
    </message>
    <message>
        <source>Dispatch the approved program to the arms.</source>
        <translation>승인된 프로그램을 로봇 팔로 전송해 실행합니다.</translation>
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
    <message>
        <source>Edit</source>
        <translation>편집</translation>
    </message>
    <message>
        <source>Apply your edits of the scene description, the problem or the program as the current artifacts, without running anything (Ctrl+E).</source>
        <translation>장면 설명, 문제, 프로그램에서 편집한 내용을 아무것도 실행하지 않고 현재 산출물로 적용합니다 (Ctrl+E).</translation>
    </message>
    <message>
        <source>&amp;New Session</source>
        <translation>새 세션(&amp;N)</translation>
    </message>
    <message>
        <source>Start a new session on the same scene</source>
        <translation>같은 장면에서 새 세션을 시작합니다</translation>
    </message>
    <message>
        <source>Open a saved session file (.nesy)</source>
        <translation>저장된 세션 파일(.nesy)을 엽니다</translation>
    </message>
    <message>
        <source>Save the session: every artifact and attempt</source>
        <translation>세션을 저장합니다: 모든 산출물과 시도</translation>
    </message>
    <message>
        <source>Save the session under a new name</source>
        <translation>세션을 새 이름으로 저장합니다</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>실행 취소(&amp;U)</translation>
    </message>
    <message>
        <source>Undo your last edit</source>
        <translation>마지막 편집을 취소합니다</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>다시 실행(&amp;R)</translation>
    </message>
    <message>
        <source>Redo the edit you undid</source>
        <translation>취소한 편집을 다시 적용합니다</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>설정(&amp;S)…</translation>
    </message>
    <message>
        <source>LLM backend, planner, replanning, detector, executor and the arm controllers</source>
        <translation>LLM 백엔드, 계획기, 재계획, 검출기, 실행기, 로봇 팔 컨트롤러</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::AttemptDetailView</name>
    <message>
        <source>Scene description</source>
        <translation>장면 설명</translation>
    </message>
    <message>
        <source>Problem</source>
        <translation>문제</translation>
    </message>
    <message>
        <source>Program</source>
        <translation>프로그램</translation>
    </message>
    <message>
        <source>The user message sent to the LLM (images not repeated).</source>
        <translation>LLM에 보낸 사용자 메시지입니다 (이미지는 다시 표시하지 않음).</translation>
    </message>
    <message>
        <source>What failed before, as this attempt told the LLM; empty on a first try.</source>
        <translation>이 시도가 LLM에 알린 이전 실패 내용입니다. 첫 시도에서는 비어 있습니다.</translation>
    </message>
    <message>
        <source>The LLM&apos;s whole answer.</source>
        <translation>LLM의 응답 전체입니다.</translation>
    </message>
    <message>
        <source>What the stage produced: description, problem PDDL, plan, program or a summary.</source>
        <translation>단계가 만든 결과: 장면 설명, 문제 PDDL, 계획, 프로그램 또는 요약.</translation>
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
    <message>
        <source>The checker&apos;s findings on this attempt; hover a message for its hint.</source>
        <translation>이 시도에 대한 검사기의 발견 사항입니다. 메시지 위에 마우스를 올리면 힌트가 보입니다.</translation>
    </message>
    <message>
        <source>This attempt&apos;s artifact against its previous version.</source>
        <translation>이 시도의 산출물과 이전 버전의 비교입니다.</translation>
    </message>
    <message>
        <source>Select an attempt to see what was sent and what came back.</source>
        <translation>시도를 선택하면 보낸 내용과 받은 내용을 볼 수 있습니다.</translation>
    </message>
    <message>
        <source>No prompt: this attempt did not ask the LLM.</source>
        <translation>프롬프트 없음: 이 시도는 LLM에 요청하지 않았습니다.</translation>
    </message>
    <message>
        <source>No feedback was recorded for this replan.</source>
        <translation>이 재계획에는 기록된 피드백이 없습니다.</translation>
    </message>
    <message>
        <source>No feedback: a first try of its stage.</source>
        <translation>피드백 없음: 해당 단계의 첫 시도입니다.</translation>
    </message>
    <message>
        <source>No reply: this attempt did not ask the LLM, or no answer came.</source>
        <translation>응답 없음: 이 시도는 LLM에 요청하지 않았거나 응답을 받지 못했습니다.</translation>
    </message>
    <message>
        <source>No artifact.</source>
        <translation>산출물이 없습니다.</translation>
    </message>
    <message>
        <source>%1 of attempt #%2 against attempt #%3</source>
        <translation>%1 비교: 시도 #%2 ↔ 시도 #%3</translation>
    </message>
    <message>
        <source>%1 of attempt #%2 is its first version.</source>
        <translation>시도 #%2의 %1: 첫 버전입니다.</translation>
    </message>
    <message>
        <source>Nothing to compare: this attempt wrote no description, problem or program.</source>
        <translation>비교할 내용 없음: 이 시도는 장면 설명, 문제, 프로그램을 작성하지 않았습니다.</translation>
    </message>
    <message>
        <source>Prompt</source>
        <translation>프롬프트</translation>
    </message>
    <message>
        <source>Feedback</source>
        <translation>피드백</translation>
    </message>
    <message>
        <source>Feedback •</source>
        <translation>피드백 •</translation>
    </message>
    <message>
        <source>Reply</source>
        <translation>응답</translation>
    </message>
    <message>
        <source>Artifact</source>
        <translation>산출물</translation>
    </message>
    <message>
        <source>Diff (+%1 −%2)</source>
        <translation>차이 (+%1 −%2)</translation>
    </message>
    <message>
        <source>Diff</source>
        <translation>차이</translation>
    </message>
    <message>
        <source>Diagnostics (%1)</source>
        <translation>진단 (%1)</translation>
    </message>
    <message>
        <source>Diagnostics</source>
        <translation>진단</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1초</translation>
    </message>
    <message>
        <source>Tokens unknown: the server reported no usage</source>
        <translation>토큰 수 알 수 없음: 서버가 사용량을 알려 주지 않았습니다</translation>
    </message>
    <message>
        <source>%1 prompt + %2 completion tokens</source>
        <translation>프롬프트 토큰 %1개 + 응답 토큰 %2개</translation>
    </message>
    <message>
        <source>%1, %2 of them reasoning</source>
        <translation>%1 (그중 추론 %2개)</translation>
    </message>
    <message>
        <source>streamed: first token after %1</source>
        <translation>스트리밍: 첫 토큰까지 %1</translation>
    </message>
    <message>
        <source>%1 tokens/s</source>
        <translation>초당 %1토큰</translation>
    </message>
    <message>
        <source>The model&apos;s reasoning, where the server returned it beside the answer. It is not part of the answer, and nothing is taken from it.</source>
        <translation>서버가 응답과 따로 돌려준 모델의 추론입니다. 응답의 일부가 아니며, 여기서 아무것도 가져가지 않습니다.</translation>
    </message>
    <message>
        <source>No answer: STOP ended the call before the reply was complete.</source>
        <translation>응답 없음: 응답이 끝나기 전에 정지로 호출을 끝냈습니다.</translation>
    </message>
    <message>
        <source>No answer (%1): %2</source>
        <translation>응답 없음 (%1): %2</translation>
    </message>
    <message>
        <source>No reasoning came back beside the answer (some models keep it hidden; its tokens are counted with the reply&apos;s).</source>
        <translation>응답과 함께 돌아온 추론이 없습니다 (어떤 모델은 추론을 숨기며, 그 토큰은 응답 토큰에 포함됩니다).</translation>
    </message>
    <message>
        <source>No reasoning: this attempt did not ask the LLM.</source>
        <translation>추론 없음: 이 시도는 LLM에 묻지 않았습니다.</translation>
    </message>
    <message>
        <source>Attempt #%1 is running: this shows once it is recorded.</source>
        <translation>시도 #%1 실행 중: 기록되면 여기에 표시됩니다.</translation>
    </message>
    <message>
        <source>Waiting for the first piece of the reply…</source>
        <translation>응답의 첫 조각을 기다리는 중…</translation>
    </message>
    <message>
        <source>No reasoning has come beside the reply (yet).</source>
        <translation>(아직) 응답과 함께 온 추론이 없습니다.</translation>
    </message>
    <message>
        <source>Streaming: %1 pieces, first after %2</source>
        <translation>스트리밍 중: 조각 %1개, 첫 조각까지 %2</translation>
    </message>
    <message>
        <source>, ≈ %1 tokens/s</source>
        <translation>, 초당 약 %1토큰</translation>
    </message>
    <message>
        <source>%1. Not the answer until it is complete.</source>
        <translation>%1. 끝날 때까지는 응답이 아닙니다.</translation>
    </message>
    <message>
        <source>Reply (streaming…)</source>
        <translation>응답 (스트리밍 중…)</translation>
    </message>
    <message>
        <source>Reasoning (streaming…)</source>
        <translation>추론 (스트리밍 중…)</translation>
    </message>
    <message>
        <source>Reasoning</source>
        <translation>추론</translation>
    </message>
    <message>
        <source>Reasoning •</source>
        <translation>추론 •</translation>
    </message>
    <message>
        <source>The model is reasoning (the Reasoning tab); its reply follows.</source>
        <translation>모델이 추론하는 중입니다 (추론 탭). 응답은 그 뒤에 옵니다.</translation>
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
    <message>
        <source>%1 s</source>
        <translation>%1초</translation>
    </message>
    <message>
        <source>Round</source>
        <translation>회차</translation>
    </message>
    <message>
        <source>Tokens</source>
        <translation>토큰</translation>
    </message>
    <message>
        <source>Latency</source>
        <translation>지연 시간</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>모델</translation>
    </message>
    <message>
        <source>Every run of every stage; select one to see what was sent and what came back.</source>
        <translation>모든 단계의 모든 실행 기록입니다. 하나를 선택하면 보낸 내용과 받은 내용을 볼 수 있습니다.</translation>
    </message>
    <message>
        <source>Revert to &amp;this attempt</source>
        <translation>이 시도로 되돌리기(&amp;T)</translation>
    </message>
    <message>
        <source>Make the selected attempt&apos;s description, problem or program the current one again (as an operator edit).</source>
        <translation>선택한 시도의 장면 설명, 문제 또는 프로그램을 다시 현재 것으로 만듭니다 (운영자 편집으로 기록).</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>되돌리기</translation>
    </message>
    <message>
        <source>What the next replan tells the LLM about the failure. Edit it, then press &quot;Use this feedback&quot; (Ctrl+Return).</source>
        <translation>다음 재계획이 실패에 대해 LLM에 알릴 내용입니다. 편집한 뒤 &quot;이 피드백 사용&quot;을 누르십시오 (Ctrl+Return).</translation>
    </message>
    <message>
        <source>&amp;Use this feedback</source>
        <translation>이 피드백 사용(&amp;U)</translation>
    </message>
    <message>
        <source>The next replan sends the text as edited (Ctrl+Return in the editor).</source>
        <translation>다음 재계획이 편집한 텍스트를 그대로 보냅니다 (편집기에서 Ctrl+Return).</translation>
    </message>
    <message>
        <source>Discard &amp;changes</source>
        <translation>변경 취소(&amp;C)</translation>
    </message>
    <message>
        <source>Put back the feedback the next replan would send now.</source>
        <translation>다음 재계획이 지금 보낼 원래 피드백으로 되돌립니다.</translation>
    </message>
    <message>
        <source>Replan %1 of its loop</source>
        <translation>루프의 %1번째 재계획</translation>
    </message>
    <message>
        <source>The first try of its loop</source>
        <translation>루프의 첫 시도</translation>
    </message>
    <message>
        <source>ok</source>
        <translation>성공</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>취소됨</translation>
    </message>
    <message>
        <source>edited by operator</source>
        <translation>운영자가 편집함</translation>
    </message>
    <message>
        <source>%1 prompt + %2 completion tokens</source>
        <translation>프롬프트 토큰 %1개 + 응답 토큰 %2개</translation>
    </message>
    <message>
        <source>LLM call %1 of the stage&apos;s %2</source>
        <translation>LLM 호출 %1 (단계 전체 %2)</translation>
    </message>
    <message>
        <source>The stage&apos;s wall time</source>
        <translation>단계의 실제 경과 시간</translation>
    </message>
    <message>
        <source>%1 (simulated)</source>
        <translation>%1 (시뮬레이션)</translation>
    </message>
    <message>
        <source>The simulated LLM answered; it injected no fault.</source>
        <translation>시뮬레이션 LLM이 응답했습니다. 주입된 결함은 없습니다.</translation>
    </message>
    <message>
        <source>The simulated LLM answered with an injected fault: %1</source>
        <translation>시뮬레이션 LLM이 결함을 주입해 응답했습니다: %1</translation>
    </message>
    <message>
        <source>The next replan of %1 sends this feedback:</source>
        <translation>다음 %1 재계획이 보낼 피드백:</translation>
    </message>
    <message>
        <source>operator</source>
        <translation>운영자</translation>
    </message>
    <message>
        <source>streaming…</source>
        <translation>스트리밍 중…</translation>
    </message>
    <message>
        <source>The reply is arriving; the attempt is recorded when it is complete.</source>
        <translation>응답이 도착하는 중입니다. 응답이 끝나면 시도가 기록됩니다.</translation>
    </message>
    <message>
        <source>≈ %1</source>
        <translation>약 %1</translation>
    </message>
    <message>
        <source>Estimated while it streams; the server&apos;s count comes with the record.</source>
        <translation>스트리밍 중의 추정치입니다. 서버가 센 수는 기록과 함께 옵니다.</translation>
    </message>
    <message>
        <source>Since the request was sent</source>
        <translation>요청을 보낸 뒤로</translation>
    </message>
    <message>
        <source>%1 characters so far</source>
        <translation>지금까지 %1자</translation>
    </message>
    <message>
        <source>?</source>
        <translation>?</translation>
    </message>
    <message>
        <source>Tokens unknown: the server reported no usage</source>
        <translation>토큰 수 알 수 없음: 서버가 사용량을 알려 주지 않았습니다</translation>
    </message>
    <message>
        <source>%1 prompt + %2 completion tokens, %3 of them reasoning</source>
        <translation>프롬프트 토큰 %1개 + 응답 토큰 %2개 (그중 추론 %3개)</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::CameraDock</name>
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
        <source>The camera now. Detection boxes are on the captured frame.</source>
        <translation>현재 카메라 영상입니다. 검출 상자는 캡처된 프레임에 표시됩니다.</translation>
    </message>
    <message>
        <source>Ca&amp;ptured</source>
        <translation>캡처(&amp;P)</translation>
    </message>
    <message>
        <source>The frame the pipeline perceived, with its detection boxes.</source>
        <translation>파이프라인이 인식한 프레임과 그 검출 상자입니다.</translation>
    </message>
    <message>
        <source>&amp;Live</source>
        <translation>실시간(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Masks</source>
        <translation>마스크(&amp;M)</translation>
    </message>
    <message>
        <source>Dept&amp;h</source>
        <translation>깊이(&amp;H)</translation>
    </message>
    <message>
        <source>Frames per second the live picture arrives at.</source>
        <translation>실시간 영상이 들어오는 초당 프레임 수입니다.</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>중지됨</translation>
    </message>
    <message>
        <source>%1 fps</source>
        <translation>%1 fps</translation>
    </message>
    <message>
        <source>The camera now: %1.</source>
        <translation>현재 카메라 영상: %1.</translation>
    </message>
    <message>
        <source>No live picture: there is no scene to render and no camera opened.</source>
        <translation>실시간 영상 없음: 렌더링할 장면도, 열린 카메라도 없습니다.</translation>
    </message>
    <message>
        <source>Tint each detection&apos;s mask over the frame.</source>
        <translation>각 검출의 마스크를 프레임 위에 색으로 겹쳐 표시합니다.</translation>
    </message>
    <message>
        <source>Masks belong to the captured frame&apos;s detections.</source>
        <translation>마스크는 캡처된 프레임의 검출에만 있습니다.</translation>
    </message>
    <message>
        <source>The captured frame&apos;s detections have no masks (or there is no frame).</source>
        <translation>캡처된 프레임의 검출에 마스크가 없습니다 (또는 프레임이 없습니다).</translation>
    </message>
    <message>
        <source>Show the depth image (near bright, far dark, black = no reading).</source>
        <translation>깊이 영상을 표시합니다 (가까우면 밝게, 멀면 어둡게, 검정 = 측정값 없음).</translation>
    </message>
    <message>
        <source>This camera source has no depth stream.</source>
        <translation>이 카메라 소스에는 깊이 스트림이 없습니다.</translation>
    </message>
    <message>
        <source>The captured frame has no depth image (a reopened session keeps only its colour image).</source>
        <translation>캡처된 프레임에 깊이 영상이 없습니다 (다시 연 세션에는 컬러 영상만 남습니다).</translation>
    </message>
    <message>
        <source>&amp;Source</source>
        <translation>소스(&amp;S)</translation>
    </message>
    <message>
        <source>Not opened — %1</source>
        <translation>열지 못함 — %1</translation>
    </message>
    <message>
        <source>The remembered camera source did not open — %1</source>
        <translation>기억된 카메라 소스를 열지 못했습니다 — %1</translation>
    </message>
    <message>
        <source>the simulated camera has no scene to render yet</source>
        <translation>시뮬레이션 카메라가 아직 렌더링할 장면이 없습니다</translation>
    </message>
    <message>
        <source>The camera source stopped — %1</source>
        <translation>카메라 소스가 멈췄습니다 — %1</translation>
    </message>
    <message>
        <source>&amp;Simulated camera (scene)</source>
        <translation>시뮬레이션 카메라(장면)(&amp;S)</translation>
    </message>
    <message>
        <source>The D455 rendering the scene&apos;s cell, with its noise.</source>
        <translation>장면의 셀을 잡음과 함께 렌더링하는 D455입니다.</translation>
    </message>
    <message>
        <source>There is no scene to render yet.</source>
        <translation>아직 렌더링할 장면이 없습니다.</translation>
    </message>
    <message>
        <source>Video devices</source>
        <translation>비디오 장치</translation>
    </message>
    <message>
        <source>The camera at %1 (V4L2), asked for the scene camera&apos;s image size.</source>
        <translation>%1의 카메라(V4L2), 장면 카메라의 이미지 크기로 요청합니다.</translation>
    </message>
    <message>
        <source>No video devices found (%1)</source>
        <translation>비디오 장치를 찾지 못했습니다(%1)</translation>
    </message>
    <message>
        <source>Video &amp;File…</source>
        <translation>비디오 파일(&amp;F)…</translation>
    </message>
    <message>
        <source>A recording (AVI, MP4, MKV, …) of the scene camera&apos;s image size; it loops.</source>
        <translation>장면 카메라의 이미지 크기로 된 녹화(AVI, MP4, MKV, …)이며, 반복 재생됩니다.</translation>
    </message>
    <message>
        <source>Device &amp;Path…</source>
        <translation>장치 경로(&amp;P)…</translation>
    </message>
    <message>
        <source>A video device by its path or index, for one not listed above.</source>
        <translation>위 목록에 없는 비디오 장치를 경로나 번호로 지정합니다.</translation>
    </message>
    <message>
        <source>nothing yet</source>
        <translation>아직 없음</translation>
    </message>
    <message>
        <source>The live picture&apos;s source: %1.</source>
        <translation>실시간 화면의 소스: %1.</translation>
    </message>
    <message>
        <source>%1
The live picture shows: %2.</source>
        <translation>%1
실시간 화면: %2.</translation>
    </message>
    <message>
        <source>Choose the live picture&apos;s source: the simulated camera, a video device or a video file. Now: %1.</source>
        <translation>실시간 화면의 소스를 고릅니다: 시뮬레이션 카메라, 비디오 장치 또는 비디오 파일. 현재: %1.</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::CameraFrameView</name>
    <message>
        <source>Click a box to select it; right-click, F2 or Delete to rename or delete it.</source>
        <translation>상자를 클릭하면 선택됩니다. 마우스 오른쪽 버튼, F2 또는 Delete로 이름을 바꾸거나 삭제합니다.</translation>
    </message>
    <message>
        <source>The detection&apos;s new label: Enter applies it, Escape cancels.</source>
        <translation>검출의 새 레이블: Enter로 적용하고 Escape로 취소합니다.</translation>
    </message>
    <message>
        <source>&amp;Rename…</source>
        <translation>이름 바꾸기(&amp;R)…</translation>
    </message>
    <message>
        <source>Give this detection another label (the atoms are derived again).</source>
        <translation>이 검출에 다른 레이블을 붙입니다 (원자식을 다시 도출합니다).</translation>
    </message>
    <message>
        <source>&amp;Delete</source>
        <translation>삭제(&amp;D)</translation>
    </message>
    <message>
        <source>Drop this detection: perception did not see it (the atoms are derived again).</source>
        <translation>이 검출을 버립니다: 인식 결과에서 제외합니다 (원자식을 다시 도출합니다).</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::CameraSource</name>
    <message>
        <source>Open a Video File</source>
        <translation>비디오 파일 열기</translation>
    </message>
    <message>
        <source>Videos (*.avi *.mp4 *.mkv *.mov *.webm *.m4v);;All files (*)</source>
        <translation>비디오 (*.avi *.mp4 *.mkv *.mov *.webm *.m4v);;모든 파일 (*)</translation>
    </message>
    <message>
        <source>Video Device</source>
        <translation>비디오 장치</translation>
    </message>
    <message>
        <source>Device &amp;path or index (/dev/video0 or 0):</source>
        <translation>장치 경로 또는 번호(&amp;P) (/dev/video0 또는 0):</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::CodeEditor</name>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: %2 [%3]</source>
        <translation>%1: %2 [%3]</translation>
    </message>
    <message>
        <source>Hint: %1</source>
        <translation>힌트: %1</translation>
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
    <message>
        <source>Click a diagnostic (or press Enter on it) to go to its place in the text</source>
        <translation>진단을 클릭하거나 선택 후 Enter를 누르면 텍스트의 해당 위치로 이동합니다</translation>
    </message>
    <message>
        <source>Diagnostics: %1</source>
        <translation>진단: %1</translation>
    </message>
    <message>
        <source>error</source>
        <translation>오류</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>경고</translation>
    </message>
    <message>
        <source>note</source>
        <translation>참고</translation>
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
        <source>E&amp;xamples</source>
        <translation>예시(&amp;X)</translation>
    </message>
    <message>
        <source>Goals this scene&apos;s task catalogue knows (the paper&apos;s demonstrations)</source>
        <translation>이 장면의 작업 목록에 있는 목표 (논문의 시연 예)</translation>
    </message>
    <message>
        <source>What the arms should achieve, in plain words. Enter submits it and runs the next stage (Describe, then Formulate); Up and Down walk the goals given before.</source>
        <translation>로봇 팔이 이루어야 할 목표를 평범한 말로 적으십시오. Enter 키로 제출하면 다음 단계(설명, 그다음 정식화)가 실행되고, Up/Down 키로 이전에 입력한 목표를 오갑니다.</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::LiveCameraFeed</name>
    <message>
        <source>The camera source has no more frames (%1).</source>
        <translation>카메라 소스에 더 이상 프레임이 없습니다 (%1).</translation>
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
    <message>
        <source>Open &amp;Recent</source>
        <translation>최근 세션 열기(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>편집(&amp;E)</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::OperatorController</name>
    <message>
        <source>Nothing to replan.</source>
        <translation>재계획할 것이 없습니다.</translation>
    </message>
    <message>
        <source>Stopping: the running stage stops at its next check.</source>
        <translation>정지 중: 실행 중인 단계가 다음 확인 시점에 멈춥니다.</translation>
    </message>
    <message>
        <source>Stop: nothing is running.</source>
        <translation>정지: 실행 중인 것이 없습니다.</translation>
    </message>
    <message>
        <source>No edits to apply.</source>
        <translation>적용할 편집 내용이 없습니다.</translation>
    </message>
    <message>
        <source>Running %1 (replan %2)…</source>
        <translation>%1 단계 실행 중 (재계획 %2)…</translation>
    </message>
    <message>
        <source>Running %1…</source>
        <translation>%1 단계 실행 중…</translation>
    </message>
    <message>
        <source>Internal error: %1</source>
        <translation>내부 오류: %1</translation>
    </message>
    <message>
        <source>the simulated cell (simulator: no real arm moves)</source>
        <translation>시뮬레이션 셀 (시뮬레이터: 실제 로봇 팔은 움직이지 않음)</translation>
    </message>
    <message>
        <source>Dispatch</source>
        <translation>전송</translation>
    </message>
    <message>
        <source>Dispatch the approved program to %1?</source>
        <translation>승인된 프로그램을 전송하시겠습니까? 대상: %1</translation>
    </message>
    <message>
        <source>STOP (Esc) halts both arms at any time.</source>
        <translation>정지(Esc)를 누르면 언제든지 두 팔이 멈춥니다.</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>실행 취소(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>%1 실행 취소(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>다시 실행(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>%1 다시 실행(&amp;R)</translation>
    </message>
    <message>
        <source>Dispatch cancelled: nothing was sent.</source>
        <translation>전송 취소됨: 아무것도 보내지 않았습니다.</translation>
    </message>
    <message>
        <source>Cannot run %1 now.</source>
        <translation>지금은 %1 단계를 실행할 수 없습니다.</translation>
    </message>
    <message>
        <source>%1 done.</source>
        <translation>%1 단계 완료.</translation>
    </message>
    <message>
        <source>The program does what the plan says; dry-run clean.</source>
        <translation>프로그램이 계획대로 동작합니다. 모의 실행에 문제가 없습니다.</translation>
    </message>
    <message>
        <source>Effect check passed; motion failed: %1</source>
        <translation>효과 검사는 통과했지만 동작이 실패했습니다: %1</translation>
    </message>
    <message>
        <source>Delete detection &apos;%1&apos;</source>
        <translation>검출 &apos;%1&apos; 삭제</translation>
    </message>
    <message>
        <source>Rename detection &apos;%1&apos; to &apos;%2&apos;</source>
        <translation>검출 &apos;%1&apos;의 이름을 &apos;%2&apos;(으)로 변경</translation>
    </message>
    <message>
        <source>Dry-run first: the 3D view previews the states the dry run reached.</source>
        <translation>먼저 모의 실행하십시오: 3D 보기는 모의 실행이 도달한 상태를 미리 보여 줍니다.</translation>
    </message>
    <message>
        <source>%1 (simulated)</source>
        <translation>%1 (시뮬레이션)</translation>
    </message>
    <message>
        <source>Approve</source>
        <translation>승인</translation>
    </message>
    <message>
        <source>Approve this plan, program and dry-run for dispatch? Any later edit withdraws the approval.</source>
        <translation>이 계획, 프로그램, 모의 실행 결과를 전송할 수 있도록 승인하시겠습니까? 이후에 편집하면 승인이 취소됩니다.</translation>
    </message>
    <message>
        <source>Not approved.</source>
        <translation>승인하지 않았습니다.</translation>
    </message>
    <message>
        <source>%1 not moved: %2</source>
        <translation>%1을(를) 옮기지 않았습니다: %2</translation>
    </message>
    <message>
        <source>Move section %1 to (%2, %3)</source>
        <translation>구역 %1을(를) (%2, %3)(으)로 이동</translation>
    </message>
    <message>
        <source>the UR controllers (%1): the arms move</source>
        <translation>UR 컨트롤러(%1): 팔이 실제로 움직입니다</translation>
    </message>
    <message>
        <source>%1 arm at %2:%3 (RTDE %4)</source>
        <translation>%2:%3의 %1 팔 (RTDE %4)</translation>
    </message>
    <message>
        <source>Playback stopped (a dry run&apos;s replay: no arm moved).</source>
        <translation>재생을 멈췄습니다 (모의 실행의 재생이며, 로봇 팔은 움직이지 않았습니다).</translation>
    </message>
    <message>
        <source>Dispatch done: the goal is reached.</source>
        <translation>전송 완료: 목표에 도달했습니다.</translation>
    </message>
    <message>
        <source>Dispatch done, but the goal does not hold in the cell.</source>
        <translation>전송은 끝났지만 셀에서 목표가 이루어지지 않았습니다.</translation>
    </message>
    <message>
        <source>%1 could not run.</source>
        <translation>%1 단계를 실행하지 못했습니다.</translation>
    </message>
    <message>
        <source>%1 stopped by the operator.</source>
        <translation>운영자가 %1 단계를 정지했습니다.</translation>
    </message>
    <message>
        <source>%1 stopped by the operator: %2</source>
        <translation>운영자가 %1 단계를 정지했습니다: %2</translation>
    </message>
    <message>
        <source>%1 failed (%2).</source>
        <translation>%1 단계 실패 (%2).</translation>
    </message>
    <message>
        <source>%1 failed (%2): %3</source>
        <translation>%1 단계 실패 (%2): %3</translation>
    </message>
    <message>
        <source>left arm</source>
        <translation>왼팔</translation>
    </message>
    <message>
        <source>right arm</source>
        <translation>오른팔</translation>
    </message>
    <message>
        <source>plan (arms chosen at the dry run)</source>
        <translation>계획 (팔은 모의 실행에서 정해짐)</translation>
    </message>
    <message>
        <source>program</source>
        <translation>프로그램</translation>
    </message>
    <message>
        <source>problem PDDL</source>
        <translation>문제 PDDL</translation>
    </message>
    <message>
        <source>The camera took this before the last dispatch moved the cell: it is not the cell now. Describe to look again before planning.</source>
        <translation>이 영상은 마지막 전송으로 셀이 바뀌기 전에 찍은 것이라 지금의 셀이 아닙니다. 계획하기 전에 설명을 실행해 다시 살펴보십시오.</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::OperatorEdits</name>
    <message>
        <source>Edit scene description</source>
        <translation>장면 설명 편집</translation>
    </message>
    <message>
        <source>Edit problem PDDL</source>
        <translation>문제 PDDL 편집</translation>
    </message>
    <message>
        <source>Edit robot program</source>
        <translation>로봇 프로그램 편집</translation>
    </message>
    <message>
        <source>Revert to attempt #%1</source>
        <translation>시도 #%1(으)로 되돌리기</translation>
    </message>
    <message>
        <source>Edit goal</source>
        <translation>목표 편집</translation>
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
    <message>
        <source>%1+ tokens</source>
        <translation>%1개 이상의 토큰</translation>
    </message>
    <message>
        <source>At least this many: a server reported no usage for some calls.</source>
        <translation>최소 이만큼입니다: 일부 호출에서 서버가 사용량을 알려 주지 않았습니다.</translation>
    </message>
    <message>
        <source>Tokens of every LLM call of the session</source>
        <translation>이 세션의 모든 LLM 호출의 토큰</translation>
    </message>
    <message>
        <source>The reply is streaming. Tokens per second are estimated from what has arrived (about four characters a token); the server&apos;s count replaces the estimate when the reply is complete.</source>
        <translation>응답이 스트리밍 중입니다. 초당 토큰 수는 도착한 내용으로 추정하며 (토큰 하나에 약 네 글자), 응답이 끝나면 서버가 센 수로 바뀝니다.</translation>
    </message>
    <message>
        <source>First token %1 s</source>
        <translation>첫 토큰 %1초</translation>
    </message>
    <message>
        <source>≈ %1 tokens/s · first token %2 s</source>
        <translation>초당 약 %1토큰 · 첫 토큰 %2초</translation>
    </message>
    <message>
        <source>%1 tokens/s · first token %2 s</source>
        <translation>초당 %1토큰 · 첫 토큰 %2초</translation>
    </message>
    <message>
        <source>Tokens unknown · first token %1 s</source>
        <translation>토큰 수 알 수 없음 · 첫 토큰 %1초</translation>
    </message>
    <message>
        <source>The last streamed reply: its completion tokens per second as the server counted them, and the time from sending to its first piece.</source>
        <translation>마지막으로 스트리밍된 응답: 서버가 센 응답 토큰의 초당 수와, 보낸 뒤 첫 조각까지의 시간입니다.</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::PerceivedAtomsView</name>
    <message>
        <source>Atom</source>
        <translation>원자식</translation>
    </message>
    <message>
        <source>Confidence</source>
        <translation>신뢰도</translation>
    </message>
    <message>
        <source>Evidence</source>
        <translation>근거</translation>
    </message>
    <message>
        <source>What the camera supports, derived from the detections. Select an atom to light up its boxes.</source>
        <translation>검출로부터 도출한, 카메라가 뒷받침하는 사실입니다. 원자식을 선택하면 해당 상자가 강조됩니다.</translation>
    </message>
    <message>
        <source>nothing detected there</source>
        <translation>그 자리에 검출된 것 없음</translation>
    </message>
    <message>
        <source>Derived from no detection lying there.</source>
        <translation>그 자리에 놓인 검출이 없다는 사실에서 도출했습니다.</translation>
    </message>
    <message>
        <source>Derived from the detections: %1</source>
        <translation>다음 검출에서 도출했습니다: %1</translation>
    </message>
    <message>
        <source>No perceived atoms yet: they appear after Describe, each with the detections it rests on.</source>
        <translation>아직 인식된 원자식이 없습니다: 설명 단계 후 각 원자식이 근거가 되는 검출과 함께 나타납니다.</translation>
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
    <message>
        <source>The plan on the arms&apos; lanes. Click an action to see the state after it in the 3D view.</source>
        <translation>로봇 팔별 레인에 표시된 계획입니다. 동작을 클릭하면 그 동작 후의 상태를 3D 보기에서 볼 수 있습니다.</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::PlaybackBar</name>
    <message>
        <source>Back to the end of the previous step (Left)</source>
        <translation>이전 스텝의 끝으로 돌아가기 (Left)</translation>
    </message>
    <message>
        <source>Play the dry run (Space)</source>
        <translation>모의 실행 재생 (Space)</translation>
    </message>
    <message>
        <source>On to the end of the next step (Right)</source>
        <translation>다음 스텝의 끝으로 넘어가기 (Right)</translation>
    </message>
    <message>
        <source>Drag to scrub through the dry run</source>
        <translation>드래그하여 모의 실행을 탐색합니다</translation>
    </message>
    <message>
        <source>Dry-run time: now / total</source>
        <translation>모의 실행 시간: 현재 / 전체</translation>
    </message>
    <message>
        <source>The robot-program step running at this time</source>
        <translation>이 시점에 실행 중인 로봇 프로그램 스텝</translation>
    </message>
    <message>
        <source>Playback speed</source>
        <translation>재생 속도</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Reset the camera to the home view (Home)</source>
        <translation>카메라를 기본 보기로 되돌리기 (Home)</translation>
    </message>
    <message>
        <source>Pause the dry run (Space)</source>
        <translation>모의 실행 일시 정지 (Space)</translation>
    </message>
    <message>
        <source>no dry run</source>
        <translation>모의 실행 없음</translation>
    </message>
    <message>
        <source>step –/%1</source>
        <translation>스텝 –/%1</translation>
    </message>
    <message>
        <source>step %1/%2 %3</source>
        <translation>스텝 %1/%2 %3</translation>
    </message>
    <message>
        <source>%1 s / %2 s</source>
        <translation>%1초 / %2초</translation>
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
    <message>
        <source>Problem</source>
        <translation>문제</translation>
    </message>
    <message>
        <source>The problem PDDL, checked against the domain while you type</source>
        <translation>입력하는 동안 도메인에 맞춰 검사되는 문제 PDDL</translation>
    </message>
    <message>
        <source>Diff</source>
        <translation>차이</translation>
    </message>
    <message>
        <source>Changes from the previous version of the problem</source>
        <translation>이전 버전의 문제와 달라진 부분</translation>
    </message>
    <message>
        <source>The live check of the problem against the domain</source>
        <translation>도메인에 대한 문제의 실시간 검사</translation>
    </message>
    <message>
        <source>Checking…</source>
        <translation>검사 중…</translation>
    </message>
    <message>
        <source>Diff (+%1 −%2)</source>
        <translation>차이 (+%1 −%2)</translation>
    </message>
    <message>
        <source>No problems found</source>
        <translation>발견된 문제 없음</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s)</source>
        <translation>
            <numerusform>오류 %n개</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s)</source>
        <translation>
            <numerusform>경고 %n개</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n note(s)</source>
        <translation>
            <numerusform>참고 %n개</numerusform>
        </translation>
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
    <message>
        <source>The check of the program before it runs: syntax, names, primitives, arguments</source>
        <translation>실행 전 프로그램 검사: 구문, 이름, 기본 동작, 인수</translation>
    </message>
    <message>
        <source>Click a finding to go to its line</source>
        <translation>발견 사항을 클릭하면 해당 줄로 이동합니다</translation>
    </message>
    <message>
        <source>The effect check: does the program move the blocks as the plan says</source>
        <translation>효과 검사: 프로그램이 계획대로 블록을 옮기는지 확인합니다</translation>
    </message>
    <message>
        <source>Static check: no findings</source>
        <translation>정적 검사: 발견 사항 없음</translation>
    </message>
    <message numerus="yes">
        <source>Static check: %n finding(s)</source>
        <translation>
            <numerusform>정적 검사: 발견 사항 %n건</numerusform>
        </translation>
    </message>
    <message>
        <source>Effect check passed.</source>
        <translation>효과 검사를 통과했습니다.</translation>
    </message>
    <message>
        <source>Effect check failed.</source>
        <translation>효과 검사에 실패했습니다.</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::ProgressPanel</name>
    <message>
        <source>The pipeline stage that is running</source>
        <translation>실행 중인 파이프라인 단계</translation>
    </message>
    <message>
        <source>Progress of the running step</source>
        <translation>실행 중인 단계의 진행 상황</translation>
    </message>
    <message>
        <source>How far the running step is; a moving bar when it cannot tell</source>
        <translation>실행 중인 단계가 얼마나 진행되었는지; 알 수 없으면 움직이는 막대</translation>
    </message>
    <message>
        <source>Seconds since the stage started</source>
        <translation>단계가 시작된 뒤 지난 초</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>취소</translation>
    </message>
    <message>
        <source>Cancel the running step: it stops at its next check and is recorded as cancelled (same as STOP, Esc)</source>
        <translation>실행 중인 단계를 취소합니다: 다음 확인 지점에서 멈추고 취소됨으로 기록됩니다(정지, Esc와 같음)</translation>
    </message>
    <message>
        <source>Cancel the running step</source>
        <translation>실행 중인 단계 취소</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1초</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::SceneCanvas3d</name>
    <message>
        <source>Drag to orbit, Shift+drag or middle-drag to pan, wheel to zoom, double-click for the home view</source>
        <translation>드래그: 회전, Shift+드래그 또는 가운데 버튼 드래그: 이동, 휠: 확대/축소, 더블클릭: 기본 보기</translation>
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
    <name>nesy::widgets::SceneGeometry</name>
    <message>
        <source>basket</source>
        <translation>바구니</translation>
    </message>
    <message>
        <source>camera</source>
        <translation>카메라</translation>
    </message>
    <message>
        <source>left arm</source>
        <translation>왼팔</translation>
    </message>
    <message>
        <source>right arm</source>
        <translation>오른팔</translation>
    </message>
    <message>
        <source>%1 arm</source>
        <translation>%1 팔</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::SceneView3d</name>
    <message>
        <source>Cell at rest</source>
        <translation>정지 상태의 셀</translation>
    </message>
    <message>
        <source>Planned state</source>
        <translation>계획된 상태</translation>
    </message>
    <message>
        <source>Dry run: ready</source>
        <translation>모의 실행: 준비됨</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 실패: %2</translation>
    </message>
    <message>
        <source>Dry run, step %1 of %2 — %3</source>
        <translation>모의 실행, 스텝 %1/%2 — %3</translation>
    </message>
    <message>
        <source>Drag: orbit · Shift+drag: pan · Wheel: zoom · Double-click: home view</source>
        <translation>드래그: 회전 · Shift+드래그: 이동 · 휠: 확대/축소 · 더블클릭: 기본 보기</translation>
    </message>
    <message>
        <source>No robot model loaded</source>
        <translation>로봇 모델이 로드되지 않음</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::SectionsDock</name>
    <message>
        <source>Table sections</source>
        <translation>테이블 구역</translation>
    </message>
    <message>
        <source>Section</source>
        <translation>구역</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>이름</translation>
    </message>
    <message>
        <source>x (m)</source>
        <translation>x (미터)</translation>
    </message>
    <message>
        <source>y (m)</source>
        <translation>y (미터)</translation>
    </message>
    <message>
        <source>Blocks on it</source>
        <translation>놓인 블록</translation>
    </message>
    <message>
        <source>Where each table section stands, in metres in the world frame. Edit x or y (F2 or a double-click) to recalibrate a section; Ctrl+Z undoes it.</source>
        <translation>각 테이블 구역의 위치(월드 좌표계, 미터). x나 y를 편집하면(F2 또는 더블클릭) 구역을 다시 보정합니다. Ctrl+Z로 되돌립니다.</translation>
    </message>
    <message>
        <source>(free)</source>
        <translation>(비어 있음)</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::SessionDocument</name>
    <message>
        <source>Open Session</source>
        <translation>세션 열기</translation>
    </message>
    <message>
        <source>NeSyPlan sessions (*.nesy);;All files (*)</source>
        <translation>NeSyPlan 세션 (*.nesy);;모든 파일 (*)</translation>
    </message>
    <message>
        <source>New Session</source>
        <translation>새 세션</translation>
    </message>
    <message>
        <source>Cannot start a session: %1</source>
        <translation>세션을 시작할 수 없습니다: %1</translation>
    </message>
    <message>
        <source>The session could not be opened:
%1</source>
        <translation>세션을 열 수 없습니다:
%1</translation>
    </message>
    <message>
        <source>Cannot resume %1: %2</source>
        <translation>세션을 이어서 열 수 없습니다: %1: %2</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>열었습니다: %1</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>설정</translation>
    </message>
    <message>
        <source>The new settings cannot be used: %1</source>
        <translation>새 설정을 사용할 수 없습니다: %1</translation>
    </message>
    <message>
        <source>Save Session</source>
        <translation>세션 저장</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>저장했습니다: %1</translation>
    </message>
    <message>
        <source>There is no session to save.</source>
        <translation>저장할 세션이 없습니다.</translation>
    </message>
    <message>
        <source>A stage is running: save when it is done, or press STOP first.</source>
        <translation>단계가 실행 중입니다: 끝난 뒤 저장하거나 먼저 정지를 누르십시오.</translation>
    </message>
    <message>
        <source>Unsaved Session</source>
        <translation>저장되지 않은 세션</translation>
    </message>
    <message>
        <source>The session has changes that are not saved. Save them first?</source>
        <translation>세션에 저장되지 않은 변경 사항이 있습니다. 먼저 저장하시겠습니까?</translation>
    </message>
    <message>
        <source>Save Session As</source>
        <translation>다른 이름으로 세션 저장</translation>
    </message>
    <message>
        <source>NeSyPlan sessions (*.nesy)</source>
        <translation>NeSyPlan 세션 (*.nesy)</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>자동 저장 실패: %1</translation>
    </message>
    <message>
        <source>Edits typed into the editors are not applied, and the session is not saved. Apply the edits and save the session first?</source>
        <translation>편집기에 입력한 내용이 적용되지 않았고 세션도 저장되지 않았습니다. 먼저 편집 내용을 적용하고 세션을 저장하시겠습니까?</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation>설정</translation>
    </message>
    <message>
        <source>&amp;LLM</source>
        <translation>LLM(&amp;L)</translation>
    </message>
    <message>
        <source>Pla&amp;nner</source>
        <translation>계획기(&amp;N)</translation>
    </message>
    <message>
        <source>&amp;Pipeline</source>
        <translation>파이프라인(&amp;P)</translation>
    </message>
    <message>
        <source>Pe&amp;rception</source>
        <translation>인식(&amp;R)</translation>
    </message>
    <message>
        <source>E&amp;xecution</source>
        <translation>실행(&amp;X)</translation>
    </message>
    <message>
        <source>&amp;Interface</source>
        <translation>인터페이스(&amp;I)</translation>
    </message>
    <message>
        <source>Which LLM answers the pipeline&apos;s prompts</source>
        <translation>파이프라인의 프롬프트에 응답할 LLM</translation>
    </message>
    <message>
        <source>Simulated (no model; answers are labelled simulated)</source>
        <translation>시뮬레이션 (모델 없음, 응답에 시뮬레이션 표시)</translation>
    </message>
    <message>
        <source>HTTP (an OpenAI-compatible endpoint)</source>
        <translation>HTTP (OpenAI 호환 엔드포인트)</translation>
    </message>
    <message>
        <source>Replay a recorded cassette</source>
        <translation>녹화된 카세트 재생</translation>
    </message>
    <message>
        <source>&amp;Backend:</source>
        <translation>백엔드(&amp;B):</translation>
    </message>
    <message>
        <source>The endpoint&apos;s prefix; /chat/completions is appended (e.g. https://api.openai.com/v1)</source>
        <translation>엔드포인트의 접두 주소입니다. 뒤에 /chat/completions가 붙습니다 (예: https://api.openai.com/v1)</translation>
    </message>
    <message>
        <source>Base &amp;URL:</source>
        <translation>기본 URL(&amp;U):</translation>
    </message>
    <message>
        <source>The model requests are addressed to; empty for the default</source>
        <translation>요청을 보낼 모델입니다. 비워 두면 기본값을 사용합니다</translation>
    </message>
    <message>
        <source>&amp;Model:</source>
        <translation>모델(&amp;M):</translation>
    </message>
    <message>
        <source>The NAME of the environment variable holding the API key. The key itself is never typed here or saved; empty sends no key (local servers).</source>
        <translation>API 키가 들어 있는 환경 변수의 이름입니다. 키 자체는 여기에 입력하거나 저장하지 않습니다. 비워 두면 키를 보내지 않습니다 (로컬 서버).</translation>
    </message>
    <message>
        <source>e.g. OPENAI_API_KEY</source>
        <translation>예: OPENAI_API_KEY</translation>
    </message>
    <message>
        <source>Whether the variable is set in this program&apos;s environment (its value is not shown)</source>
        <translation>이 프로그램의 환경에 변수가 설정되어 있는지 여부 (값은 표시하지 않음)</translation>
    </message>
    <message>
        <source>API &amp;key variable:</source>
        <translation>API 키 변수(&amp;K):</translation>
    </message>
    <message>
        <source>The cassette (*.cassette.json) whose recorded answers are replayed</source>
        <translation>녹화된 응답을 재생할 카세트 (*.cassette.json)</translation>
    </message>
    <message>
        <source>Bro&amp;wse…</source>
        <translation>찾아보기(&amp;W)…</translation>
    </message>
    <message>
        <source>Choose a cassette file</source>
        <translation>카세트 파일을 선택합니다</translation>
    </message>
    <message>
        <source>Replay cassette</source>
        <translation>재생할 카세트</translation>
    </message>
    <message>
        <source>Cassettes (*.cassette.json);;All files (*)</source>
        <translation>카세트 (*.cassette.json);;모든 파일 (*)</translation>
    </message>
    <message>
        <source>&amp;Cassette:</source>
        <translation>카세트(&amp;C):</translation>
    </message>
    <message>
        <source>The simulator&apos;s seed: the same seed gives the same answers and faults</source>
        <translation>시뮬레이터의 시드: 같은 시드는 같은 응답과 결함을 만듭니다</translation>
    </message>
    <message>
        <source>&amp;Seed:</source>
        <translation>시드(&amp;S):</translation>
    </message>
    <message>
        <source>Append every exchange to this cassette, to replay it later; empty: none</source>
        <translation>나중에 재생할 수 있도록 모든 주고받은 내용을 이 카세트에 덧붙입니다. 비워 두면 기록하지 않습니다</translation>
    </message>
    <message>
        <source>&amp;Record to:</source>
        <translation>기록할 파일(&amp;R):</translation>
    </message>
    <message>
        <source>The planner that solves the checked problem</source>
        <translation>검사를 통과한 문제를 풀 계획기</translation>
    </message>
    <message>
        <source>&amp;Planner:</source>
        <translation>계획기(&amp;P):</translation>
    </message>
    <message>
        <source>Seconds per planner run; past it the run fails as planner.limit</source>
        <translation>계획기 실행당 제한 시간(초)입니다. 넘으면 planner.limit 오류로 실패합니다</translation>
    </message>
    <message>
        <source> s</source>
        <translation>초</translation>
    </message>
    <message>
        <source>&amp;Time limit:</source>
        <translation>시간 제한(&amp;T):</translation>
    </message>
    <message>
        <source>none</source>
        <translation>없음</translation>
    </message>
    <message>
        <source>default: %1</source>
        <translation>기본값: %1</translation>
    </message>
    <message>
        <source>Re-prompts per loop after the first answer (the paper: 4)</source>
        <translation>첫 응답 이후 루프당 다시 요청하는 횟수 (논문: 4)</translation>
    </message>
    <message>
        <source>&amp;Max replans:</source>
        <translation>최대 재계획 횟수(&amp;M):</translation>
    </message>
    <message>
        <source>&amp;Fallback to the built-in translator</source>
        <translation>내장 변환기로 대체(&amp;F)</translation>
    </message>
    <message>
        <source>After the LLM&apos;s program attempts, try the deterministic plan-to-program translator</source>
        <translation>LLM의 프로그램 시도가 끝나면 결정론적 계획-프로그램 변환기를 시도합니다</translation>
    </message>
    <message>
        <source>&amp;Closed loop: look at the cell after every primitive</source>
        <translation>폐루프(&amp;C): 기본 동작마다 셀을 확인</translation>
    </message>
    <message>
        <source>While executing, compare the camera&apos;s view with the plan after each primitive</source>
        <translation>실행 중 각 기본 동작 후 카메라 영상을 계획과 비교합니다</translation>
    </message>
    <message>
        <source>Simulator: which faults it injects into its answers</source>
        <translation>시뮬레이터: 응답에 주입할 결함</translation>
    </message>
    <message>
        <source>The paper&apos;s rates (Table 1)</source>
        <translation>논문의 비율 (표 1)</translation>
    </message>
    <message>
        <source>None</source>
        <translation>없음</translation>
    </message>
    <message>
        <source>Fault &amp;profile:</source>
        <translation>결함 프로필(&amp;P):</translation>
    </message>
    <message>
        <source>Simulator: the chance that an answer to a fix request removes the fault</source>
        <translation>시뮬레이터: 수정 요청에 대한 응답이 결함을 없앨 확률</translation>
    </message>
    <message>
        <source>&amp;Repair probability:</source>
        <translation>복구 확률(&amp;R):</translation>
    </message>
    <message>
        <source>What finds the blocks in the camera&apos;s frame</source>
        <translation>카메라 프레임에서 블록을 찾는 검출기</translation>
    </message>
    <message>
        <source>Built-in colour detector</source>
        <translation>내장 색상 검출기</translation>
    </message>
    <message>
        <source>HTTP detector (a Grounded-SAM-style server)</source>
        <translation>HTTP 검출기 (Grounded-SAM 방식 서버)</translation>
    </message>
    <message>
        <source>&amp;Detector:</source>
        <translation>검출기(&amp;D):</translation>
    </message>
    <message>
        <source>The detector server&apos;s endpoint, e.g. http://127.0.0.1:8000/detect</source>
        <translation>검출기 서버의 엔드포인트, 예: http://127.0.0.1:8000/detect</translation>
    </message>
    <message>
        <source>Detector &amp;URL:</source>
        <translation>검출기 URL(&amp;U):</translation>
    </message>
    <message>
        <source>The simulated camera&apos;s size, WIDTHxHEIGHT (64x36 to 8192x8192)</source>
        <translation>시뮬레이션 카메라의 크기, 너비x높이 (64x36 ~ 8192x8192)</translation>
    </message>
    <message>
        <source>&amp;Camera resolution:</source>
        <translation>카메라 해상도(&amp;C):</translation>
    </message>
    <message>
        <source>What carries out an approved program</source>
        <translation>승인된 프로그램을 실행하는 실행기</translation>
    </message>
    <message>
        <source>Simulated cell</source>
        <translation>시뮬레이션 셀</translation>
    </message>
    <message>
        <source>UR controllers (two real arms)</source>
        <translation>UR 컨트롤러 (실제 로봇 팔 2대)</translation>
    </message>
    <message>
        <source>&amp;Executor:</source>
        <translation>실행기(&amp;E):</translation>
    </message>
    <message>
        <source>&amp;Left arm controller:</source>
        <translation>왼팔 컨트롤러(&amp;L):</translation>
    </message>
    <message>
        <source>&amp;Right arm controller:</source>
        <translation>오른팔 컨트롤러(&amp;R):</translation>
    </message>
    <message>
        <source>The interface&apos;s language; applies the next time NeSyPlan starts</source>
        <translation>인터페이스 언어입니다. NeSyPlan을 다음에 시작할 때 적용됩니다</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>시스템 기본값</translation>
    </message>
    <message>
        <source>English</source>
        <translation>English</translation>
    </message>
    <message>
        <source>Korean</source>
        <translation>한국어</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>언어(&amp;L):</translation>
    </message>
    <message>
        <source>the cassette&apos;s model</source>
        <translation>카세트의 모델</translation>
    </message>
    <message>
        <source>no key is sent</source>
        <translation>키를 보내지 않음</translation>
    </message>
    <message>
        <source>set in this environment</source>
        <translation>이 환경에 설정됨</translation>
    </message>
    <message>
        <source>not set in this environment</source>
        <translation>이 환경에 설정되지 않음</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>not a whole number from 0 to %1</source>
        <translation>0부터 %1 사이의 정수가 아닙니다</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not an environment variable&apos;s name</source>
        <translation>&apos;%1&apos;은(는) 환경 변수 이름이 아닙니다</translation>
    </message>
    <message>
        <source>LLM backend</source>
        <translation>LLM 백엔드</translation>
    </message>
    <message>
        <source>Base URL</source>
        <translation>기본 URL</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>모델</translation>
    </message>
    <message>
        <source>API key variable</source>
        <translation>API 키 변수</translation>
    </message>
    <message>
        <source>Cassette</source>
        <translation>카세트</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>시드</translation>
    </message>
    <message>
        <source>Record to</source>
        <translation>기록할 파일</translation>
    </message>
    <message>
        <source>Planner</source>
        <translation>계획기</translation>
    </message>
    <message>
        <source>Planner options</source>
        <translation>계획기 옵션</translation>
    </message>
    <message>
        <source>Time limit</source>
        <translation>시간 제한</translation>
    </message>
    <message>
        <source>Max replans</source>
        <translation>최대 재계획 횟수</translation>
    </message>
    <message>
        <source>Fault profile</source>
        <translation>결함 프로필</translation>
    </message>
    <message>
        <source>Repair probability</source>
        <translation>복구 확률</translation>
    </message>
    <message>
        <source>Detector</source>
        <translation>검출기</translation>
    </message>
    <message>
        <source>Detector URL</source>
        <translation>검출기 URL</translation>
    </message>
    <message>
        <source>Camera resolution</source>
        <translation>카메라 해상도</translation>
    </message>
    <message>
        <source>Executor</source>
        <translation>실행기</translation>
    </message>
    <message>
        <source>Left arm controller</source>
        <translation>왼팔 컨트롤러</translation>
    </message>
    <message>
        <source>Right arm controller</source>
        <translation>오른팔 컨트롤러</translation>
    </message>
    <message>
        <source>This arm&apos;s UR controller: host, host:script_port or host:script_port:rtde_port, e.g. 192.168.1.10:30002:30004 (an IPv6 address in brackets, [fe80::1]:30002). A port not given is the controller&apos;s default: 30002 for scripts, 30004 for RTDE. Leave it empty to use the address the scene file gives for this arm.</source>
        <translation>이 팔의 UR 컨트롤러: 호스트, 호스트:스크립트_포트 또는 호스트:스크립트_포트:rtde_포트, 예: 192.168.1.10:30002:30004 (IPv6 주소는 대괄호 안에, [fe80::1]:30002). 지정하지 않은 포트는 컨트롤러 기본값입니다: 스크립트 30002, RTDE 30004. 비워 두면 장면 파일이 이 팔에 지정한 주소를 사용합니다.</translation>
    </message>
    <message>
        <source>host[:script_port[:rtde_port]] — empty: the scene file&apos;s</source>
        <translation>호스트[:스크립트_포트[:rtde_포트]] — 비우면 장면 파일의 주소</translation>
    </message>
    <message>
        <source>Which OpenAI-compatible service the endpoint is: how the key travels, which token limit it takes, what it refuses. Choosing one fills in its URL and key variable.</source>
        <translation>엔드포인트가 어떤 OpenAI 호환 서비스인지: 키를 보내는 방식, 받는 토큰 한도, 거부하는 것. 하나를 고르면 그 URL과 키 변수가 채워집니다.</translation>
    </message>
    <message>
        <source>From the URL</source>
        <translation>URL에서 판단</translation>
    </message>
    <message>
        <source>llama.cpp server</source>
        <translation>llama.cpp 서버</translation>
    </message>
    <message>
        <source>Gemini (OpenAI-compatible)</source>
        <translation>Gemini (OpenAI 호환)</translation>
    </message>
    <message>
        <source>Anthropic (OpenAI-compatible)</source>
        <translation>Anthropic (OpenAI 호환)</translation>
    </message>
    <message>
        <source>Other OpenAI-compatible server</source>
        <translation>그 밖의 OpenAI 호환 서버</translation>
    </message>
    <message>
        <source>Pro&amp;vider:</source>
        <translation>제공자(&amp;V):</translation>
    </message>
    <message>
        <source>Sent as reasoning_effort to models that think before they answer (o-series, GPT-5, …); not sent: the model&apos;s default</source>
        <translation>답하기 전에 추론하는 모델(o 계열, &apos;GPT-5&apos; 등)에 reasoning_effort로 보냅니다. 보내지 않으면 모델의 기본값입니다</translation>
    </message>
    <message>
        <source>Not sent</source>
        <translation>보내지 않음</translation>
    </message>
    <message>
        <source>Reasoning &amp;effort:</source>
        <translation>추론 강도(&amp;E):</translation>
    </message>
    <message>
        <source>The camera image&apos;s detail for the model: low sends it at 512 pixels (fewer tokens), high and auto within the provider&apos;s limits</source>
        <translation>모델에 보내는 카메라 이미지의 세부 수준: &apos;low&apos;는 512픽셀로 보내고 (토큰이 적음), &apos;high&apos;와 &apos;auto&apos;는 제공자의 한도 안에서 보냅니다</translation>
    </message>
    <message>
        <source>Image &amp;detail:</source>
        <translation>이미지 세부 수준(&amp;D):</translation>
    </message>
    <message>
        <source>S&amp;tream replies: show each reply in the attempts as it arrives</source>
        <translation>응답 스트리밍(&amp;T): 응답이 도착하는 대로 시도 목록에 표시</translation>
    </message>
    <message>
        <source>Ask the server for the reply as it is written (server-sent events); STOP ends it at once. Off, the reply comes whole.</source>
        <translation>서버에 응답을 쓰는 대로 보내 달라고 요청합니다 (서버 전송 이벤트). 정지하면 곧바로 끝납니다. 끄면 응답이 한 번에 옵니다.</translation>
    </message>
    <message>
        <source>key as &apos;Authorization: Bearer&apos;</source>
        <translation>키는 &apos;Authorization: Bearer&apos;로</translation>
    </message>
    <message>
        <source>key in the &apos;%1&apos; header</source>
        <translation>키는 &apos;%1&apos; 헤더로</translation>
    </message>
    <message>
        <source>token limit as max_completion_tokens</source>
        <translation>토큰 한도는 max_completion_tokens로</translation>
    </message>
    <message>
        <source>token limit as max_tokens</source>
        <translation>토큰 한도는 max_tokens로</translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; in the query</source>
        <translation>쿼리에 &apos;%1=%2&apos;</translation>
    </message>
    <message>
        <source>By the URL: %1 — %2</source>
        <translation>URL로 판단: %1 — %2</translation>
    </message>
    <message>
        <source>Provider</source>
        <translation>제공자</translation>
    </message>
    <message>
        <source>Reasoning effort</source>
        <translation>추론 강도</translation>
    </message>
    <message>
        <source>Image detail</source>
        <translation>이미지 세부 수준</translation>
    </message>
    <message>
        <source>token limit by the model&apos;s name</source>
        <translation>토큰 한도는 모델 이름에 따라</translation>
    </message>
</context>
<context>
    <name>nesy::widgets::TextDiffView</name>
    <message>
        <source>Changes from the previous version: removed lines start with &quot;-&quot;, added lines with &quot;+&quot;.</source>
        <translation>이전 버전과 달라진 부분: 삭제된 줄은 &quot;-&quot;로, 추가된 줄은 &quot;+&quot;로 시작합니다.</translation>
    </message>
    <message>
        <source>Nothing to compare yet.</source>
        <translation>아직 비교할 내용이 없습니다.</translation>
    </message>
    <message>
        <source>No changes from the previous version.</source>
        <translation>이전 버전과 달라진 부분이 없습니다.</translation>
    </message>
</context>
<context>
    <name>nesyplan-operator</name>
    <message>
        <source>Recover Session</source>
        <translation>세션 복구</translation>
    </message>
    <message>
        <source>NeSyPlan did not close cleanly last time. Recover the session it autosaved (%1)?</source>
        <translation>NeSyPlan이 지난번에 정상적으로 종료되지 않았습니다. 자동 저장된 세션(%1)을 복구하시겠습니까?</translation>
    </message>
    <message>
        <source>The settings are saved; they apply when the running stage is done and the session is opened again, or at the next start.</source>
        <translation>설정을 저장했습니다. 실행 중인 단계가 끝난 뒤 세션을 다시 열거나 다음에 시작할 때 적용됩니다.</translation>
    </message>
</context>
</TS>
