<robot name="r"><link name="root"/><link name="b"/><link name="c"/>
  <joint name="rb" type="fixed"><parent link="root"/><child link="b"/></joint>
  <joint name="bc" type="fixed"><parent link="b"/><child link="c"/></joint>
  <joint name="cc" type="fixed"><parent link="c"/><child link="c"/></joint></robot>
